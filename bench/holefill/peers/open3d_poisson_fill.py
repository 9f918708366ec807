#!/usr/bin/python3
"""Open3D peer of the hole-filling benchmark (bench/holefill): Poisson
reconstruction of the holed cloud, resampled near the holes.

    /usr/bin/python3 open3d_poisson_fill.py POINTS.bin --case CASE.json --out SAMPLES.bin
        (--normals NORMALS.bin | --estimate-normals K) [--depth 8] [--threads T] [--seed 1]

1. Normals: --normals gives them (the truth's); --estimate-normals K computes
   them, timed apart as "normals_seconds": estimate_normals(
   KDTreeSearchParamKNN(K)), then orient_normals_consistent_tangent_plane(K).
2. "seconds": TriangleMesh.create_from_point_cloud_poisson(cloud, depth=D,
   n_threads=T) (width 0, scale 1.1, no linear fit: Open3D's defaults),
   untrimmed (the densities it returns are not used).
3. "sample_seconds": the mesh's triangles whose centroid is within
   R + 2.5 s + their extent of a hole centre (CASE.json's holes and spacing
   s; 2 s more than the 0.5 s the scorer keeps, so that the samples it keeps
   are not at the crop's border), sampled with
   sample_points_poisson_disk(round(their area x CASE.json's density)),
   Open3D's sample elimination (init_factor 5), after
   o3d.utility.random.seed(--seed).
Writes every sample to SAMPLES.bin (bench/common/point_files.hpp's format;
hole_bench score --rule samples keeps those inside the hole balls grown by
0.5 s) and prints one JSON line: tool, method, n, threads, seconds,
[normals_seconds,] sample_seconds, triangles, crop_triangles, crop_area,
samples, peak_rss_mib, params.

Threads: OMP_NUM_THREADS is set to --threads before open3d is imported
unless the caller already set it (Open3D's legacy geometry code uses OpenMP).
"""
import argparse
import json
import os
import resource
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "neighborhoods", "peers"))
from open3d_neighborhoods import fail, read_bin, write_bin  # noqa: E402  (the shared .bin reader and writer)

CROP_MARGIN = 2.5  # spacings beyond the hole radius


def parse_args():
    p = argparse.ArgumentParser(description="Open3D Poisson hole filling harness")
    p.add_argument("points")
    p.add_argument("--case", required=True, help="hole_bench cut's case.json")
    p.add_argument("--out", required=True, help="the samples (.bin)")
    normals = p.add_mutually_exclusive_group(required=True)
    normals.add_argument("--normals", help="NORMALS.bin, one row per point")
    normals.add_argument("--estimate-normals", type=int, metavar="K", help="PCA over K neighbors + MST orientation")
    p.add_argument("--depth", type=int, default=8, help="octree depth (default 8)")
    p.add_argument("--threads", type=int, default=os.cpu_count())
    p.add_argument("--seed", type=int, default=1)
    a = p.parse_args()
    if a.threads < 1:
        p.error("--threads expects a positive integer")
    if a.estimate_normals is not None and a.estimate_normals < 3:
        p.error("--estimate-normals needs K >= 3")
    return a


def main():
    args = parse_args()
    os.environ.setdefault("OMP_NUM_THREADS", str(args.threads))
    import numpy as np
    import open3d as o3d  # after OMP_NUM_THREADS is set

    o3d.utility.set_verbosity_level(o3d.utility.VerbosityLevel.Error)
    try:
        with open(args.case) as f:
            case = json.load(f)
    except (OSError, ValueError) as e:
        fail(f"cannot read '{args.case}': {e}")
    s, density = case["spacing"], case["density"]

    points = read_bin(args.points)
    cloud = o3d.geometry.PointCloud(o3d.utility.Vector3dVector(points))
    if args.normals:
        normals = read_bin(args.normals)
        if normals.shape != points.shape:
            fail(f"'{args.normals}' has {normals.shape[0]} rows, '{args.points}' {points.shape[0]}")
        cloud.normals = o3d.utility.Vector3dVector(normals)

    result = {}
    if args.estimate_normals:
        k = args.estimate_normals
        t0 = time.perf_counter()
        cloud.estimate_normals(o3d.geometry.KDTreeSearchParamKNN(k))
        cloud.orient_normals_consistent_tangent_plane(k)
        result["normals_seconds"] = round(time.perf_counter() - t0, 6)

    t0 = time.perf_counter()
    mesh, _densities = o3d.geometry.TriangleMesh.create_from_point_cloud_poisson(
        cloud, depth=args.depth, n_threads=args.threads)
    seconds = time.perf_counter() - t0

    t0 = time.perf_counter()
    vertices = np.asarray(mesh.vertices)
    triangles = np.asarray(mesh.triangles)
    corners = vertices[triangles]                      # (t, 3, 3)
    centroids = corners.mean(axis=1)
    extents = np.linalg.norm(corners - centroids[:, None, :], axis=2).max(axis=1)
    near = np.zeros(len(triangles), dtype=bool)
    for h in case["holes"]:
        reach = h["radius"] + CROP_MARGIN * s
        near |= np.linalg.norm(centroids - np.asarray(h["centre"]), axis=1) <= reach + extents
    crop = o3d.geometry.TriangleMesh(mesh.vertices, o3d.utility.Vector3iVector(triangles[near]))
    crop.remove_unreferenced_vertices()
    area = crop.get_surface_area() if near.any() else 0.0
    count = int(round(area * density))
    if count > 0:
        o3d.utility.random.seed(args.seed)
        samples = np.asarray(crop.sample_points_poisson_disk(count).points)
    else:
        samples = np.zeros((0, 3))
    sample_seconds = time.perf_counter() - t0
    write_bin(args.out, samples)

    out = {
        "tool": "open3d",
        "method": "poisson-fill",
        "n": int(points.shape[0]),
        "threads": args.threads,
        "seconds": round(seconds, 6),
        **result,
        "sample_seconds": round(sample_seconds, 6),
        "triangles": len(triangles),
        "crop_triangles": int(near.sum()),
        "crop_area": area,
        "samples": int(samples.shape[0]),
        "peak_rss_mib": round(resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024, 1),
        "params": {"depth": args.depth, "trimmed": False, "crop_margin_spacings": CROP_MARGIN,
                   "density": density, "seed": args.seed,
                   **({"normals_k": args.estimate_normals} if args.estimate_normals else {})},
        "open3d": o3d.__version__,
    }
    print(json.dumps(out, separators=(",", ":")))


if __name__ == "__main__":
    main()
