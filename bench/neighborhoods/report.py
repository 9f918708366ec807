#!/usr/bin/env python3
"""Tables of the neighborhood benchmark from run.sh's results.jsonl (stdlib only).

    python3 bench/neighborhoods/report.py build-bench/neighborhoods/results.jsonl

Timing tables: the median of the repeats per (set, operation, tool, threads),
the peak RSS, and each peer's time and RSS divided by pcflow's (above 1:
pcflow is faster or leaner). pcflow's orientation row includes its own KNN,
as the peers' do; "pcflow_shared_knn" is orientByMst alone on the KNN the
PCA already built (pipelines/normals.yaml), shown but not used for ratios. Then the orientation quality table and a check
of the issue's targets.
"""
import json
import statistics
import sys
from collections import defaultdict

PEERS = ["cgal", "pcl", "open3d"]
OPS = [("knn", "KNN k=16, all points"), ("normals", "PCA normals k=16 (incl. KNN)"),
       ("orient", "orientation k=16 (MST)")]
TARGET_SPEEDUP = {"knn": 1.5, "normals": 1.5, "orient": 3.0}


def load(path):
    timings, quality = {}, defaultdict(dict)
    with open(path) as f:
        for line in f:
            line = line.strip()
            if not line:
                continue
            r = json.loads(line)
            if r.get("failed"):
                continue
            # orient rows: pcflow-mst is "pcflow", pcflow-mst_shared_knn "pcflow_shared_knn"
            tool = r["tool"].replace("pcflow-mst", "pcflow") if r["op"] == "orient" and "agree" not in r else r["tool"]
            if "agree" in r:
                quality[r["set"]][r["tool"]] = (r["agree"], statistics.median(r["seconds"]), r.get("consistent", float("nan")))
            else:
                timings[(r["set"], r["op"], tool, r["threads"])] = (statistics.median(r["seconds"]), r["peak_rss_mib"])
    return timings, quality


def fmt_s(x):
    return f"{x:.3f}" if x < 10 else f"{x:.1f}"


def timing_tables(timings):
    out, checks = [], []
    sets = sorted({k[0] for k in timings}, key=lambda s: ("bunny" in s, s))
    threads = sorted({k[3] for k in timings})
    for op, title in OPS:
        out.append(f"### {title}\n")
        head = "| set | tool | " + " | ".join(f"{t} thr s" for t in threads) + " | peak RSS MiB | " + \
               " | ".join(f"peer/pcflow {t} thr" for t in threads) + " | RSS peer/pcflow |"
        out += [head, "|" + "---|" * (head.count("|") - 1)]
        for s in sets:
            base = {t: timings.get((s, op, "pcflow", t)) for t in threads}
            if not any(base.values()):
                continue
            for tool in ["pcflow", "pcflow_shared_knn"] + PEERS:
                row = {t: timings.get((s, op, tool, t)) for t in threads}
                if not any(row.values()):
                    continue
                secs = [fmt_s(row[t][0]) if row[t] else "–" for t in threads]
                rss = max(v[1] for v in row.values() if v)
                ratios = []
                for t in threads:
                    ratios.append(f"{row[t][0] / base[t][0]:.2f}×" if row[t] and base[t] and tool in PEERS else "")
                base_rss = max(v[1] for v in base.values() if v)
                rss_ratio = f"{rss / base_rss:.2f}" if tool in PEERS else ""
                out.append(f"| {s} | {tool} | " + " | ".join(secs) + f" | {rss:.0f} | " + " | ".join(ratios) +
                           f" | {rss_ratio} |")
            for t in threads:
                peers = [timings[(s, op, p, t)] for p in PEERS if (s, op, p, t) in timings]
                if peers and base[t]:
                    fastest = min(p[0] for p in peers)
                    checks.append((f"{op} {s} {t} thr: ≥ {TARGET_SPEEDUP[op]}× the fastest peer (fastest / pcflow)",
                                   fastest / base[t][0], fastest / base[t][0] >= TARGET_SPEEDUP[op]))
            peers_rss = [timings[(s, op, p, t)][1] for p in PEERS for t in threads if (s, op, p, t) in timings]
            if peers_rss:
                ours = max(v[1] for v in base.values() if v)
                checks.append((f"{op} {s}: peak RSS ≤ the leanest peer (leanest / pcflow)", min(peers_rss) / ours,
                               ours <= min(peers_rss)))
        out.append("")
    return out, checks


QUALITY_TOOLS = ["pcflow-mst", "pcflow-scale_space", "pcflow-viewpoint", "cgal", "open3d"]


def quality_table(quality):
    out, checks = [], []
    if not quality:
        return out, checks
    out.append("### Orientation quality\n")
    out.append("Each cell: signs agreeing with the true normals (up to one global flip) / "
               "points agreeing with their nearest neighbor (seconds).\n")
    head = "| set | " + " | ".join(QUALITY_TOOLS) + " |"
    out += [head, "|" + "---|" * (len(QUALITY_TOOLS) + 1)]

    def order(s):
        shape, _, rest = s.partition("-")
        noise = float(rest.split("noise")[1]) if "noise" in rest else 99
        return ("bunny" in s, shape, noise)

    for s in sorted(quality, key=order):
        cells = []
        for tool in QUALITY_TOOLS:
            v = quality[s].get(tool)
            cells.append(f"{100 * v[0]:.2f}% / {100 * v[2]:.2f}% ({fmt_s(v[1])} s)" if v else "–")
        out.append(f"| {s} | " + " | ".join(cells) + " |")
        if "noise" in s:
            noise = float(s.split("noise")[1])
            target = 0.999 if noise <= 0.25 else 0.99
            best = max((quality[s][t][0], t) for t in QUALITY_TOOLS if t.startswith("pcflow-") and t in quality[s])
            checks.append((f"quality {s}: ≥ {100 * target:.1f}% (best pcflow method: {best[1]})", best[0],
                           best[0] >= target))
    out.append("")
    return out, checks


def main():
    timings, quality = load(sys.argv[1])
    lines, checks = timing_tables(timings)
    more, qchecks = quality_table(quality)
    lines += more
    lines.append("### Targets\n")
    lines += ["| target | measured | met |", "|---|---|---|"]
    for name, value, ok in checks + qchecks:
        shown = f"{100 * value:.2f}%" if name.startswith("quality") else f"{value:.2f}"
        lines.append(f"| {name} | {shown} | {'yes' if ok else '**no**'} |")
    print("\n".join(lines))


if __name__ == "__main__":
    main()
