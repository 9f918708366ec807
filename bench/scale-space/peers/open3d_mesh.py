#!/usr/bin/python3
"""Open3D peer of the scale-space meshing benchmark (bench/scale-space).

    /usr/bin/python3 open3d_mesh.py bpa|poisson POINTS.bin --out MESH.ply
        (--normals NORMALS.bin | --estimate-normals K) [--threads T]
        [--radii R1,R2,...] [--depth D]

Library calls timed ("seconds"):
  bpa     : o3d.geometry.TriangleMesh.create_from_point_cloud_ball_pivoting(
            cloud, o3d.utility.DoubleVector(radii)), radii absolute (the run
            passes multiples of the input's mean nearest-neighbor distance);
  poisson : o3d.geometry.TriangleMesh.create_from_point_cloud_poisson(
            cloud, depth=D, n_threads=T) (width 0, scale 1.1, no linear
            fit: Open3D's defaults), untrimmed: the densities it returns are
            not used to cut low-density triangles away.
Normals: --normals gives them (the true ones, Fig. 13); --estimate-normals K
computes them, timed apart as "normals_seconds": estimate_normals(
KDTreeSearchParamKNN(K)), then orient_normals_consistent_tangent_plane(K)
(Open3D's MST orientation). "read_seconds" (the .bin files into a
PointCloud) and "write_seconds" (write_triangle_mesh) are not in "seconds".

Threads: Open3D has no thread-count setting of its own; its legacy geometry
code uses OpenMP, so OMP_NUM_THREADS is set to --threads before open3d is
imported unless the caller already set it, and the driver pins the process
with taskset. Prints one JSON line: tool, method, n, threads, seconds,
[normals_seconds,] read_seconds, write_seconds, triangles, vertices,
peak_rss_mib (getrusage: the whole process, Python and Open3D included),
loaded_rss_mib (the peak before any timed call: the interpreter, Open3D and
the input), params.
"""
import argparse
import json
import os
import resource
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "neighborhoods", "peers"))
from open3d_neighborhoods import fail, read_bin  # noqa: E402  (the shared .bin reader)


def peak_rss_mib():
    return round(resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024, 1)


def parse_args():
    p = argparse.ArgumentParser(description="Open3D meshing harness")
    p.add_argument("method", choices=["bpa", "poisson"])
    p.add_argument("points")
    p.add_argument("--out", required=True, help="the mesh (.ply)")
    normals = p.add_mutually_exclusive_group(required=True)
    normals.add_argument("--normals", help="NORMALS.bin, one row per point")
    normals.add_argument("--estimate-normals", type=int, metavar="K", help="PCA over K neighbors + MST orientation")
    p.add_argument("--threads", type=int, default=os.cpu_count())
    p.add_argument("--radii", help="bpa: comma-separated ball radii, absolute")
    p.add_argument("--depth", type=int, default=8, help="poisson: octree depth (default 8)")
    a = p.parse_args()
    if a.threads < 1:
        p.error("--threads expects a positive integer")
    if a.estimate_normals is not None and a.estimate_normals < 3:
        p.error("--estimate-normals needs K >= 3")
    if a.method == "bpa":
        if not a.radii:
            p.error("bpa needs --radii")
        try:
            a.radii = [float(r) for r in a.radii.split(",")]
        except ValueError:
            p.error(f"--radii expects comma-separated numbers, got '{a.radii}'")
        if not all(r > 0 for r in a.radii):
            p.error("--radii must be positive")
    return a


def main():
    args = parse_args()
    os.environ.setdefault("OMP_NUM_THREADS", str(args.threads))
    import numpy as np
    import open3d as o3d  # after OMP_NUM_THREADS is set

    o3d.utility.set_verbosity_level(o3d.utility.VerbosityLevel.Error)

    t0 = time.perf_counter()
    points = read_bin(args.points)
    cloud = o3d.geometry.PointCloud(o3d.utility.Vector3dVector(points))
    if args.normals:
        normals = read_bin(args.normals)
        if normals.shape != points.shape:
            fail(f"'{args.normals}' has {normals.shape[0]} rows, '{args.points}' {points.shape[0]}")
        cloud.normals = o3d.utility.Vector3dVector(normals)
    read_seconds = time.perf_counter() - t0
    loaded_rss = peak_rss_mib()

    result = {}
    if args.estimate_normals:
        k = args.estimate_normals
        t0 = time.perf_counter()
        cloud.estimate_normals(o3d.geometry.KDTreeSearchParamKNN(k))
        cloud.orient_normals_consistent_tangent_plane(k)
        result["normals_seconds"] = round(time.perf_counter() - t0, 6)

    t0 = time.perf_counter()
    if args.method == "bpa":
        mesh = o3d.geometry.TriangleMesh.create_from_point_cloud_ball_pivoting(
            cloud, o3d.utility.DoubleVector(args.radii))
        params = {"radii": args.radii}
    else:
        mesh, _densities = o3d.geometry.TriangleMesh.create_from_point_cloud_poisson(
            cloud, depth=args.depth, n_threads=args.threads)
        params = {"depth": args.depth, "trimmed": False}
    seconds = time.perf_counter() - t0
    if args.estimate_normals:
        params["normals_k"] = args.estimate_normals

    t0 = time.perf_counter()
    if not o3d.io.write_triangle_mesh(args.out, mesh, write_ascii=False):
        fail(f"cannot write '{args.out}'")
    write_seconds = time.perf_counter() - t0

    out = {
        "tool": "open3d",
        "method": args.method,
        "n": int(points.shape[0]),
        "threads": args.threads,
        "seconds": round(seconds, 6),
        **result,
        "read_seconds": round(read_seconds, 6),
        "write_seconds": round(write_seconds, 6),
        "triangles": len(mesh.triangles),
        "vertices": len(mesh.vertices),
        "peak_rss_mib": peak_rss_mib(),
        "loaded_rss_mib": loaded_rss,
        "params": params,
        "open3d": o3d.__version__,
    }
    print(json.dumps(out, separators=(",", ":")))


if __name__ == "__main__":
    main()
