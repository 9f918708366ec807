#!/usr/bin/env python3
"""The hole-filling benchmark's tables (issue 13), from the JSON lines
bench/holefill/run.sh writes: markdown on stdout, for bench/RESULTS.md.

    python3 bench/holefill/report.py bench/holefill/results.jsonl

With repeated records of one case and method (APPEND=1 reruns), the last one counts.
README.md here says what each column means.
"""
import json
import sys

METHODS = [  # (record name, row title)
    ("pcflow", "pcflow fill-holes.yaml"),
    ("pcl-mls-random", "PCL MLS RANDOM_UNIFORM_DENSITY"),
    ("pcl-mls-voxel", "PCL MLS VOXEL_GRID_DILATION"),
    ("open3d-poisson", "Open3D Poisson depth 8, Poisson-disk resampled"),
]
SHAPES = ("sphere", "torus", "wave2", "bunny")
COVERAGE_TARGET, CV_RATIO_TARGET = 0.98, 1.2


def load(path):
    cases = {}  # set -> {method: record}
    for line in open(path):
        line = line.strip()
        if line:
            r = json.loads(line)
            cases.setdefault(r["set"], {})[r["method"]] = r
    return cases


def ok(r):
    return r is not None and not r.get("failed") and not r.get("unavailable")


def fmt(x, digits=3):
    return "–" if x is None else f"{x:.{digits}g}"


def row(cells):
    return "| " + " | ".join(cells) + " |"


def case_order(cases):
    def key(s):
        r = next(iter(cases[s].values()))
        shape = SHAPES.index(r["shape"]) if r["shape"] in SHAPES else len(SHAPES)
        return shape, r["radius_spacings"], r["hole_count"]
    return sorted(cases, key=key)


def cells(r):
    """filled (in the balls), RMS, max, coverage, pollution, CV ratio, nn ratio, seconds"""
    if r is None:
        return ["–"] * 8
    if r.get("unavailable"):
        return ["not available"] + ["–"] * 7
    if r.get("failed"):
        return ["failed"] + ["–"] * 7
    s = r["case"]["spacing"]

    def spacings(key):
        return None if r[key] is None else r[key] / s
    pollution = "n/a" if r["pollution"] is None else f"{r['pollution']:,}"
    if r.get("own_holes"):
        pollution += f" (+{r['own_holes']:,} in the scan's own holes)"
    return [f"{r['filled']:,}", fmt(spacings("rms")), fmt(spacings("max")), f"{r['coverage'] * 100:.1f}%",
            pollution, fmt(r["cv_ratio"]), fmt(r["nn_ratio"]), f"{r['wall_seconds']:.1f}"]


def full_table(cases):
    out = ["**Hole filling per case, every length in pcflow's spacing s (estimateSpacing) of the truth: filled "
           "points (inside the hole balls grown by 0.5 s); their RMS and max distance to the true surface (in s); "
           "coverage (target ≥ 98%); pollution (new points outside the grown balls, target 0; the bunny's in its own "
           "holes, which pcflow fills on the uncut scan, counted apart); CV ratio of the "
           f"filled points' nearest-neighbour distances (target ≤ {CV_RATIO_TARGET}); their mean over the truth's; "
           "wall seconds**", "",
           row(["case", "s", "method", "filled", "RMS/s", "max/s", "coverage", "pollution", "CV ratio", "nn ratio",
                "seconds"]),
           "|---" * 11 + "|"]
    for s in case_order(cases):
        by = cases[s]
        first = next(iter(by.values()))
        label = f"{first['shape']} {first['case']['points']:,}, {first['hole_count']} × r {first['radius_spacings']:g}s"
        spacing = f"{first['case']['spacing']:.4g}"
        for name, title in METHODS:
            if name in by:
                out.append(row([label, spacing, title] + cells(by[name])))
                label = spacing = ""
    out.append("")
    return out


def targets(cases):
    present = [m for m in METHODS if any(m[0] in by for by in cases.values())]
    out = ["**Targets met, cases per method (of those it ran): coverage ≥ 98%, pollution 0 (n/a for Poisson), "
           f"CV ratio ≤ {CV_RATIO_TARGET}; median RMS/s over the cases**", "",
           row(["method", "cases", "coverage", "pollution", "CV ratio", "median RMS/s", "total s"]),
           "|---" * 7 + "|"]
    for name, title in present:
        rs = [by[name] for by in cases.values() if ok(by.get(name))]
        if not rs:
            out.append(row([title, "0"] + ["–"] * 5))
            continue
        rms = sorted(r["rms"] / r["case"]["spacing"] for r in rs if r["rms"] is not None)
        median = rms[len(rms) // 2] if rms else None
        out.append(row([title, str(len(rs)),
                        str(sum(r["coverage"] >= COVERAGE_TARGET for r in rs)),
                        "n/a" if all(r["pollution"] is None for r in rs) else str(sum(r["pollution"] == 0 for r in rs)),
                        str(sum(r["cv_ratio"] is not None and r["cv_ratio"] <= CV_RATIO_TARGET for r in rs)),
                        fmt(median), f"{sum(r['wall_seconds'] for r in rs):.0f}"]))
    out.append("")
    # the RMS target: pcflow's RMS at most half of Poisson's on wave2 and the bunny
    pairs = [(s, by) for s, by in cases.items() if next(iter(by.values()))["shape"] in ("wave2", "bunny")
             and ok(by.get("pcflow")) and ok(by.get("open3d-poisson"))]
    if pairs:
        met = sum(by["pcflow"]["rms"] is not None and by["open3d-poisson"]["rms"] is not None
                  and by["pcflow"]["rms"] <= by["open3d-poisson"]["rms"] / 2 for _, by in pairs)
        out += [f"pcflow's RMS ≤ half of Poisson's on wave2 and the bunny: {met} of {len(pairs)} cases.", ""]
    loads = [float(r["load"].split()[0]) for by in cases.values() for r in by.values() if "load" in r]
    if loads:
        out += [f"1-minute load average at the start of the cases: {min(loads):.1f}–{max(loads):.1f}.", ""]
    return out


def main():
    cases = load(sys.argv[1])
    print("\n".join(full_table(cases) + targets(cases)))


if __name__ == "__main__":
    main()
