#!/usr/bin/env python3
"""The denoising benchmark's tables and targets check (issue 11), from the
JSON lines bench/denoise/run.sh writes: markdown on stdout, for
bench/RESULTS.md.

    python3 bench/denoise/report.py build-bench/denoise/results.jsonl
"""
import json
import statistics
import sys

VARIANTS = [  # (record name, column title, is pcflow)
    ("pcflow-mederos", "mederos", True),
    ("pcflow-mederos-3", "mederos ×3", True),
    ("pcflow-fleishman", "fleishman", True),
    ("pcflow-fleishman-3", "fleishman ×3", True),
    ("pcflow-mls", "MLSProject", True),
    ("pcflow-mederos-k", "mederos ≤K", True),
    ("pcflow-mederos-3-k", "mederos ×3 ≤K", True),
    ("pcflow-fleishman-k", "fleishman ≤K", True),
    ("cgal-jet", "CGAL jet", False),
    ("cgal-bilateral", "CGAL bilateral", False),
    ("cgal-bilateral-mst", "bilateral + MST", False),
    ("pcl-mls", "PCL MLS", False),
]
PCFLOW = [v for v, _, ours in VARIANTS if ours]
PEERS = [v for v, _, ours in VARIANTS if not ours]
SMOOTH = ("sphere", "torus", "wave2")
SHARP = ("cube", "rounded_box", "fandisk")
SHAPE_ORDER = ("sphere", "torus", "wave2", "cube", "rounded_box", "fandisk")


def size_name(n):
    return f"{n // 1000000}M" if n % 1000000 == 0 else f"{n // 1000}k"


def load(path):
    cases = {}  # (size, shape, direction, noise) -> {variant: record}
    for line in open(path):
        line = line.strip()
        if line:
            r = json.loads(line)
            cases.setdefault((r["size"], r["shape"], r["direction"], r["noise"]), {})[r["variant"]] = r
    order = lambda key: (key[0], SHAPE_ORDER.index(key[1]) if key[1] in SHAPE_ORDER else 99, key[2], key[3])
    return dict(sorted(cases.items(), key=lambda item: order(item[0])))


def value(record, field):
    if record is None or record.get("failed"):
        return None
    return record.get(field)


def seconds(record):
    if record is None or record.get("failed"):
        return None
    return record["run"]["seconds"][0]


def case_label(key):
    _, shape, direction, noise = key
    return f"{shape} | {'iso' if direction == 'isotropic' else 'normal'} | {noise * 100:g}%"


def fmt(x, scale=1.0, digits=3):
    return "–" if x is None else f"{x * scale:.{digits}g}" if digits else f"{x * scale:.0f}"


def table(cases, size, title, field, scale, digits, shapes=None, before=True, note=""):
    keys = [k for k in cases if k[0] == size and (shapes is None or k[1] in shapes)]
    if not keys:
        return []
    out = [f"**{title}, {size_name(size)} points**{note}", ""]
    head = ["shape | noise | σ"] + (["input"] if before else []) + [t for _, t, _ in VARIANTS]
    out.append("| " + " | ".join(head) + " |")
    out.append("|" + "---|" * (len(head) + 2))
    for key in keys:
        c = cases[key]
        values = [value(c.get(v), field) for v, _, _ in VARIANTS]
        present = [x for x in values if x is not None]
        best = min(present) if present else None
        cells = [fmt(x, scale, digits) if x is None or x != best else f"**{fmt(x, scale, digits)}**" for x in values]
        row = [case_label(key)] + ([fmt(value(c.get("input"), field), scale, digits)] if before else []) + cells
        out.append("| " + " | ".join(row) + " |")
    out.append("")
    return out


def timing_table(cases, size):
    keys = [k for k in cases if k[0] == size]
    if not keys:
        return []
    out = [f"**Seconds (peak RSS MiB), {size_name(size)} points, {cases[keys[0]]['pcflow-mls']['run']['threads'] if 'pcflow-mls' in cases[keys[0]] else '?'} threads**"
           " (pcflow: neighborhoods + denoiser; jet: smoothing, its normals' seconds after the +; bilateral: PCA "
           "normals [+ MST] + smoothing; load average at the start of each case)", ""]
    head = ["shape | noise | σ", "load"] + [t for _, t, _ in VARIANTS]
    out.append("| " + " | ".join(head) + " |")
    out.append("|" + "---|" * (len(head) + 2))
    for key in keys:
        c = cases[key]
        cells = []
        for v, _, _ in VARIANTS:
            r = c.get(v)
            s = seconds(r)
            if s is None:
                cells.append("–")
                continue
            extra = f" + {r['run']['normals_seconds'][0]:.2f}" if "normals_seconds" in r["run"] else ""
            cells.append(f"{s:.2f}{extra} ({r['run']['peak_rss_mib']:.0f})")
        load_avg = c.get("input", {}).get("load", "?").split()[0]
        out.append("| " + " | ".join([case_label(key), load_avg] + cells) + " |")
    out.append("")
    return out


def mean_timing(cases, size):
    keys = [k for k in cases if k[0] == size]
    if not keys:
        return []
    out = [f"**Mean seconds and largest peak RSS over the {len(keys)} inputs of {size_name(size)} points**", "",
           "| | " + " | ".join(t for _, t, _ in VARIANTS) + " |", "|" + "---|" * (len(VARIANTS) + 1)]
    secs, rss = [], []
    for v, _, _ in VARIANTS:
        s = [seconds(cases[k].get(v)) for k in keys]
        s = [x for x in s if x is not None]
        m = [cases[k][v]["run"]["peak_rss_mib"] for k in keys if seconds(cases[k].get(v)) is not None]
        secs.append(f"{statistics.mean(s):.2f}" if s else "–")
        rss.append(f"{max(m):.0f}" if m else "–")
    out.append("| seconds | " + " | ".join(secs) + " |")
    out.append("| peak RSS MiB | " + " | ".join(rss) + " |")
    out.append("")
    return out


def best(c, variants, field):
    found = [(value(c.get(v), field), v) for v in variants if value(c.get(v), field) is not None]
    return min(found) if found else (None, None)


def title_of(variant):
    return next(t for v, t, _ in VARIANTS if v == variant)


def verdict(met, total):
    return "**met**" if total and met == total else f"**not met** ({met} of {total})" if total else "not measured"


def targets(cases):
    out = ["**Targets check**", ""]
    # (a) smooth shapes: the better of RobustDenoise and MLSProject vs the best peer
    rows, met, wins = [], 0, {}
    for key, c in cases.items():
        if key[1] not in SMOOTH:
            continue
        ours, ov = best(c, PCFLOW, "rms")
        peer, pv = best(c, PEERS, "rms")
        if ours is None or peer is None:
            continue
        ok = ours <= peer
        met += ok
        wins[title_of(ov)] = wins.get(title_of(ov), 0) + 1
        rows.append((ours / peer - 1, key, ov, pv, ours, peer, ok))
    total = len(rows)
    out.append(f"- (a) smooth shapes, every noise level: best pcflow RMS ≤ best peer RMS: {verdict(met, total)}.")
    if rows:
        worst = max(rows)
        out.append(f"  Worst case {size_name(worst[1][0])} {case_label(worst[1])}: {title_of(worst[2])} "
                   f"{worst[4]:.4g} against {title_of(worst[3])} {worst[5]:.4g} ({worst[0] * 100:+.1f}%). "
                   f"Best pcflow method per case: " + ", ".join(f"{k} {n}" for k, n in sorted(wins.items())) + ".")
        missed = [r for r in rows if not r[6]]
        if missed:
            out.append("  Not met: " + "; ".join(f"{size_name(r[1][0])} {case_label(r[1])} {r[0] * 100:+.0f}% "
                                                 f"(vs {title_of(r[3])})" for r in sorted(missed)[::-1]) + ".")
    # (b) sharp shapes
    edge_rows, rms_rows = [], []
    for key, c in cases.items():
        if key[1] not in SHARP:
            continue
        jet = value(c.get("cgal-jet"), "normal_rms_near_edges")
        ours, ov = best(c, PCFLOW, "normal_rms_near_edges")
        if jet is not None and ours is not None:
            edge_rows.append((ours / (0.5 * jet) - 1, key, ov, ours, jet))
        bil = value(c.get("cgal-bilateral"), "rms")
        ours_rms, orv = best(c, PCFLOW, "rms")
        if bil is not None and ours_rms is not None:
            rms_rows.append((ours_rms / bil - 1, key, orv, ours_rms, bil))
    e_met = sum(r[0] <= 0 for r in edge_rows)
    out.append(f"- (b) sharp shapes: near-edge normal error ≤ half of jet's: {verdict(e_met, len(edge_rows))}.")
    if edge_rows:
        w = max(edge_rows)
        out.append(f"  Worst {size_name(w[1][0])} {case_label(w[1])}: {title_of(w[2])} {w[3]:.1f}° against jet "
                   f"{w[4]:.1f}° (half: {0.5 * w[4]:.1f}°); best pcflow / jet ranges "
                   f"{min(r[3] / r[4] for r in edge_rows):.2f}–{max(r[3] / r[4] for r in edge_rows):.2f} (target 0.5).")
    r_met = sum(r[0] <= 0 for r in rms_rows)
    out.append(f"- (b) sharp shapes: RMS ≤ bilateral's: {verdict(r_met, len(rms_rows))}.")
    if rms_rows:
        w = max(rms_rows)
        out.append(f"  Worst {size_name(w[1][0])} {case_label(w[1])}: {title_of(w[2])} {w[3]:.4g} against "
                   f"bilateral {w[4]:.4g} ({w[0] * 100:+.1f}%).")
    # (c) speed and memory, the largest size
    sizes = sorted({k[0] for k in cases})
    big = [k for k in cases if k[0] == sizes[-1]] if sizes and sizes[-1] >= 1000000 else []
    if not big:
        out.append("- (c) speed at 1M points: not measured (no 1M case in this run).")
        return out
    speed = (("fleishman ≥ 2× faster than the fastest peer", "pcflow-fleishman", 2),
             ("fleishman ≤K ≥ 2× faster than the fastest peer", "pcflow-fleishman-k", 2),
             ("MLSProject ≥ 2× faster than the fastest peer", "pcflow-mls", 2),
             ("mederos faster than the fastest peer", "pcflow-mederos", 1),
             ("mederos ≤K faster than the fastest peer", "pcflow-mederos-k", 1))
    checks = {name: [] for name, _, _ in speed}
    checks["peak RSS ≤ CGAL's (each pcflow method)"] = []
    for key in big:
        c = cases[key]
        peer_secs = [(seconds(c.get(v)), v) for v in PEERS if seconds(c.get(v)) is not None]
        if not peer_secs:
            continue
        fastest, fv = min(peer_secs)
        for name, variant, factor in speed:
            s = seconds(c.get(variant))
            if s is not None:
                checks[name].append((fastest / s, factor, key, s, fastest, fv))
        cgal = [c[v]["run"]["peak_rss_mib"] for v in ("cgal-jet", "cgal-bilateral") if seconds(c.get(v)) is not None]
        if cgal:
            worst = max((c[v]["run"]["peak_rss_mib"], v) for v in PCFLOW if seconds(c.get(v)) is not None)
            checks["peak RSS ≤ CGAL's (each pcflow method)"].append((min(cgal) / worst[0], 1, key, worst[0],
                                                                     min(cgal), worst[1]))
    for name, rows in checks.items():
        m = sum(r[0] >= r[1] for r in rows)
        detail = "; ".join(
            (f"{case_label(r[2])}: {r[3]:.2f} s vs {title_of(r[5])} {r[4]:.2f} s = {r[0]:.2f}×" if "RSS" not in name
             else f"{case_label(r[2])}: largest {r[3]:.0f} MiB ({title_of(r[5])}) vs CGAL {r[4]:.0f} MiB")
            for r in rows)
        out.append(f"- (c) 1M, {name}: {verdict(m, len(rows))}. {detail}.")
    return out


def main():
    cases = load(sys.argv[1])
    sizes = sorted({k[0] for k in cases})
    out = []
    for size in sizes:
        out += table(cases, size, "RMS distance to the true surface ×10⁻³ (input: before)", "rms", 1e3, 3)
        out += table(cases, size, "Max distance to the true surface ×10⁻³", "max", 1e3, 3)
        out += table(cases, size, "RMS normal angle error, degrees, all points", "normal_rms", 1, 3, before=False)
        out += table(cases, size, "RMS normal angle error, degrees, points within 2 spacing of an edge",
                     "normal_rms_near_edges", 1, 3, shapes=SHARP, before=False)
        out += table(cases, size, "Points moved by more than 3σ", "moved_beyond_3sigma", 1, 0, before=False)
        out += mean_timing(cases, size) if size < 1000000 else timing_table(cases, size)
    out += targets(cases)
    print("\n".join(out))


if __name__ == "__main__":
    main()
