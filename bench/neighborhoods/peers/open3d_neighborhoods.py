#!/usr/bin/python3
"""Open3D peer harness for the neighborhoods benchmark.

    /usr/bin/python3 open3d_neighborhoods.py knn|normals|orient POINTS.bin
        [--threads T] [--k K] [--repeats R] [--out NORMALS.bin]

Library calls timed:
  knn     : o3d.core.nns.NearestNeighborSearch(o3d.core.Tensor(points)),
            .knn_index() (builds the nanoflann k-d tree), then
            .knn_search(points, K) for all points at once; returns the
            indices and squared distances as tensors.
  normals : legacy o3d.geometry.PointCloud.estimate_normals(
            o3d.geometry.KDTreeSearchParamKNN(K)) on a fresh cloud without
            normals (builds its KDTreeFlann inside).
  orient  : PointCloud.orient_normals_consistent_tangent_plane(K) on the
            output of estimate_normals (computed untimed).

Threads: Open3D has no thread-count setting of its own. Its legacy geometry
code (estimate_normals, orient...) uses OpenMP, so OMP_NUM_THREADS is set to
--threads before open3d is imported unless the caller already set it; the
tensor NNS search runs on TBB, which only an affinity mask limits: the driver
pins the process with taskset.
"""
import argparse
import json
import os
import resource
import sys
import time

import numpy as np


def fail(msg):
    print(f"error: {msg}", file=sys.stderr)
    sys.exit(2)


def read_bin(path):
    """uint64 count n, then n*3 little-endian float64."""
    try:
        with open(path, "rb") as f:
            header = np.fromfile(f, dtype="<u8", count=1)
            if header.size != 1:
                fail(f"'{path}' is too short to hold the uint64 point count")
            n = int(header[0])
            data = np.fromfile(f, dtype="<f8")
    except OSError as e:
        fail(f"cannot open points file '{path}': {e.strerror}")
    if n == 0:
        fail(f"'{path}' holds no points")
    if data.size != 3 * n:
        fail(f"'{path}' says {n} points but holds {data.size * 8} bytes of coordinates")
    return data.reshape(-1, 3)


def write_bin(path, normals):
    normals = np.ascontiguousarray(normals, dtype="<f8")
    with open(path, "wb") as f:
        np.array([normals.shape[0]], dtype="<u8").tofile(f)
        normals.tofile(f)


def parse_args():
    p = argparse.ArgumentParser(description="Open3D neighborhoods harness")
    p.add_argument("op", choices=["knn", "normals", "orient"])
    p.add_argument("points")
    p.add_argument("--threads", type=int, default=os.cpu_count())
    p.add_argument("--k", type=int, default=16)
    p.add_argument("--repeats", type=int, default=3)
    p.add_argument("--out")
    a = p.parse_args()
    for name in ("threads", "k", "repeats"):
        if getattr(a, name) < 1:
            p.error(f"--{name} expects a positive integer")
    if a.out and a.op == "knn":
        p.error("--out is only meaningful for normals and orient")
    return a


def main():
    args = parse_args()
    os.environ.setdefault("OMP_NUM_THREADS", str(args.threads))
    import open3d as o3d  # after OMP_NUM_THREADS is set

    o3d.utility.set_verbosity_level(o3d.utility.VerbosityLevel.Error)

    points = read_bin(args.points)
    n = points.shape[0]
    k = args.k
    if k > n:
        fail("--k is larger than the number of points")
    if args.op != "knn" and k < 3:
        fail("normals need --k >= 3")

    def cloud():
        return o3d.geometry.PointCloud(o3d.utility.Vector3dVector(points))

    seconds = []
    result = {}
    if args.op == "knn":
        dataset = o3d.core.Tensor(points)  # Float64 on CPU; also the queries
        indices = sq_dists = None
        for _ in range(args.repeats):
            indices = sq_dists = None  # free the previous repeat's result first
            t0 = time.perf_counter()
            nns = o3d.core.nns.NearestNeighborSearch(dataset)
            nns.knn_index()
            indices, sq_dists = nns.knn_search(dataset, k)
            seconds.append(time.perf_counter() - t0)
            del nns
        # Sum of distances to the farthest (K-th) neighbor.
        check = float(np.sqrt(sq_dists.numpy().max(axis=1)).sum())
    elif args.op == "normals":
        for _ in range(args.repeats):
            pcd = cloud()  # no normals yet, so estimate_normals orients nothing
            t0 = time.perf_counter()
            pcd.estimate_normals(o3d.geometry.KDTreeSearchParamKNN(k))
            seconds.append(time.perf_counter() - t0)
        normals = np.asarray(pcd.normals)
        check = float(np.abs(normals[:, 2]).mean())
    else:  # orient
        pcd = cloud()
        pcd.estimate_normals(o3d.geometry.KDTreeSearchParamKNN(k))  # not timed
        unoriented = np.asarray(pcd.normals).copy()
        for _ in range(args.repeats):
            pcd = cloud()
            pcd.normals = o3d.utility.Vector3dVector(unoriented)
            t0 = time.perf_counter()
            pcd.orient_normals_consistent_tangent_plane(k)
            seconds.append(time.perf_counter() - t0)
        normals = np.asarray(pcd.normals)
        check = int((normals[:, 2] > 0).sum())
        result["unoriented"] = 0  # Open3D orients every point it is given

    if args.out:
        write_bin(args.out, normals)

    out = {
        "tool": "open3d",
        "op": args.op,
        "n": n,
        "k": k,
        "threads": args.threads,
        "seconds": [round(s, 6) for s in seconds],
        "peak_rss_mib": round(resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024, 1),
        **result,
        "check": check,
    }
    print(json.dumps(out, separators=(",", ":")))


if __name__ == "__main__":
    main()
