#!/usr/bin/env python3
"""The scale-space meshing benchmark's tables (issue 12), from the JSON lines
bench/scale-space/run.sh writes: markdown on stdout, for bench/RESULTS.md.

    python3 bench/scale-space/report.py build-bench/scale-space/results.jsonl

With repeated records of one input and tool (APPEND=1 reruns), the last one counts.
"""
import json
import sys

VARIANTS = [  # (record name, row title, the paper's row in Fig. 13)
    ("pcflow-scale-space", "pcflow scale-space", "scale space"),
    ("pcflow-ball-pivot", "pcflow direct BallPivot", "BPA"),
    ("open3d-bpa", "Open3D BPA, radii (1.5, 3) s", "BPA"),
    ("open3d-bpa-paper", "Open3D BPA, the paper's radius", "BPA"),
    ("open3d-poisson", "Open3D Poisson (depth 8)", "Poisson"),
    ("cgal-alpha", "CGAL scale-space (alpha)", "scale space"),
    ("cgal-front", "CGAL scale-space (advancing front)", "scale space"),
]
FIG13_SHAPES = ("wave1", "wave2", "sphere", "sharp")
# Digne, Morel, Mehdi-Souzani, Lartigue 2011, Fig. 13: RMSE of the triangle barycentres to the true surface, ×10³
PAPER = {"scale space": (0.19, 0.28, 0.04, 0.04), "BPA": (0.18, 0.24, 0.04, 1.2), "Poisson": (1.5, 43, 0.24, 4)}
# mesh_score's `checks` (geometry/meshing/mesh_checks.hpp), as the checks table shows them
CHECKS = [("non_manifold_edges", "non-manifold edges"), ("non_manifold_vertices", "non-manifold vertices"),
          ("inconsistent_edges", "inconsistent edges"), ("duplicate_faces", "duplicate faces"),
          ("degenerate_faces", "degenerate faces"), ("boundary_loops", "boundary loops"),
          ("euler_characteristic", "χ"), ("self_intersections", "self-intersecting pairs")]


def load(path):
    sets = {}  # set -> {variant: record}
    for line in open(path):
        line = line.strip()
        if line:
            r = json.loads(line)
            sets.setdefault(r["set"], {})[r["variant"]] = r
    return sets


def ok(record):
    return record is not None and not record.get("failed")


def fmt(x, scale=1.0, digits=3):
    return "–" if x is None else f"{x * scale:.{digits}g}"


def size_name(n):
    if n >= 1000000 and n % 1000000 == 0:
        return f"{n // 1000000}M"
    return f"{n / 1000:.0f}k" if n >= 1000 else str(n)


def row(cells):
    return "| " + " | ".join(cells) + " |"


def present(sets, variants):
    return [v for v in VARIANTS if any(v[0] in sets[s] for s in variants)]


def fig13(sets):
    chosen = {}
    for s, by in sets.items():
        r = next(iter(by.values()))
        if r["part"] == "fig13" and r["shape"] in FIG13_SHAPES:
            chosen[r["shape"]] = s
    if not chosen:
        return []
    sizes = sorted({next(iter(sets[s].values()))["size"] for s in chosen.values()})
    names = [chosen.get(shape) for shape in FIG13_SHAPES]
    variants = present(sets, [s for s in names if s])
    out = [f"**Fig. 13: RMSE of the triangle barycentres to the true surface ×10⁻³, measured (paper), "
           f"{'/'.join(size_name(n) for n in sizes)} random samples with their true normals**", "",
           row(["method"] + list(FIG13_SHAPES)), "|---" * (len(FIG13_SHAPES) + 1) + "|"]
    for v, title, paper_row in variants:
        cells = []
        for i, s in enumerate(names):
            r = sets[s].get(v) if s else None
            cell = "failed" if r is not None and not ok(r) else fmt(r.get("barycentre_rmse") if r else None, 1e3)
            cells.append(f"{cell} ({PAPER[paper_row][i]:g})")
        out.append(row([title] + cells))
    out.append("")
    out += mesh_table(sets, names, variants, "Fig. 13 meshes", FIG13_SHAPES)
    return out


def mesh_cell(r):
    if r is None:
        return "–"
    if not ok(r):
        return "failed"
    cell = f"{r['input_vertex_fraction'] * 100:.1f}% / {r['triangles'] / 1000:.0f}k"
    return cell + (f" / {r['checks']['non_manifold_edges']}" if "checks" in r else "")


def mesh_table(sets, names, variants, title, headers):
    """Vertex fraction, triangles, non-manifold edges per method and input; then every check."""
    out = [f"**{title}: input points that are mesh vertices / triangles / non-manifold edges**", "",
           row(["method"] + list(headers)), "|---" * (len(headers) + 1) + "|"]
    for v, title_, _ in variants:
        out.append(row([title_] + [mesh_cell(sets[s].get(v)) if s else "–" for s in names]))
    out.append("")
    checked = [(title_, header, sets[s][v]) for v, title_, _ in variants for s, header in zip(names, headers)
               if s and ok(sets[s].get(v)) and "checks" in sets[s][v]]
    if checked:
        out += [f"**{title}: mesh checks**", "", row(["method", "input"] + [label for _, label in CHECKS]),
                "|---" * (len(CHECKS) + 2) + "|"]
        for title_, header, r in checked:
            out.append(row([title_, header.split(",")[0]] + [str(r["checks"][key]) for key, _ in CHECKS]))
        out.append("")
    return out


def seconds_cell(r):
    if r is None:
        return "–"
    if not ok(r):
        return "failed"
    run = r["run"]
    normals = f" + {run['normals_seconds']:.1f} normals" if "normals_seconds" in run else ""
    return f"{run['seconds']:.1f}{normals} ({run['peak_rss_mib']:.0f})"


def speed(sets):
    names, headers = [], []
    for s, by in sets.items():
        r = next(iter(by.values()))
        if r["part"] == "speed":
            names.append(s)
            noise = f", {r['noise'] * 100:g}% noise" if r["noise"] else ""
            headers.append(f"{'bunny (bun000 + bun045)' if r['shape'] == 'bunny' else r['shape']}{noise}, "
                           f"{r['size']:,} points")
    if not names:
        return []
    variants = present(sets, names)
    threads = {r["run"]["threads"] for s in names for r in sets[s].values() if ok(r)}
    loads = [float(r["load"].split()[0]) for s in names for r in sets[s].values() if "load" in r]
    out = [f"**Speed: seconds (peak RSS MiB), {'/'.join(map(str, sorted(threads)))} threads, 1-minute load "
           f"average at the start of the runs {min(loads):.1f}–{max(loads):.1f}**", "",
           "Seconds exclude reading and writing files; \"+ normals\" is Open3D's normal estimation and MST "
           "orientation; pcflow's seconds are its nodes' without the file nodes.", "",
           row(["method"] + headers), "|---" * (len(headers) + 1) + "|"]
    for v, title, _ in variants:
        out.append(row([title] + [seconds_cell(sets[s].get(v)) for s in names]))
    out.append("")
    out += mesh_table(sets, names, variants, "Speed inputs' meshes", headers)
    rms = [s for s in names if any(ok(r) and r.get("barycentre_rmse") is not None for r in sets[s].values())]
    if rms:
        out += [f"**Speed inputs: RMSE of the barycentres to the true surface ×10⁻³ (the noise's σ: "
                f"{sets[rms[0]][next(iter(sets[rms[0]]))]['noise'] * 100:g}% of the diagonal)**", "",
                row(["method"] + [headers[names.index(s)] for s in rms]), "|---" * (len(rms) + 1) + "|"]
        for v, title, _ in variants:
            cells = []
            for s in rms:
                r = sets[s].get(v)
                cells.append(fmt(r.get("barycentre_rmse"), 1e3) if ok(r) else ("–" if r is None else "failed"))
            out.append(row([title] + cells))
        out.append("")
    return out


def growth(sets):
    names = sorted((next(iter(by.values()))["size"], s) for s, by in sets.items()
                   if next(iter(by.values()))["shape"] == "sphere" and next(iter(by.values()))["noise"] > 0)
    if len(names) < 2:
        return []
    variants = present(sets, [s for _, s in names])
    noise = next(iter(sets[names[0][1]].values()))["noise"]
    out = [f"**Growth: seconds (peak RSS MiB) on the sphere with {noise * 100:g}% noise**", "",
           row(["points"] + [t for _, t, _ in variants]), "|---" * (len(variants) + 1) + "|"]
    for n, s in names:
        out.append(row([f"{n:,}"] + [seconds_cell(sets[s].get(v)) for v, _, _ in variants]))
    out.append("")
    return out


def main():
    sets = load(sys.argv[1])
    print("\n".join(fig13(sets) + speed(sets) + growth(sets)))


if __name__ == "__main__":
    main()
