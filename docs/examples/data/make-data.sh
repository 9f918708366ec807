#!/usr/bin/env bash
# Regenerates the small example files the node pages read (run from the
# repository root after a build): torus.xyz and torus.normals, 3000 points of
# pcflow's own Sample with their exact normals, split as a scanner's points
# and a separate normals file; wave-hole.off, a 25 x 25 height-field grid
# z = 0.2 cos 5x cos 5y on [-1, 1]^2 with a 5 x 5 hole in the middle.
set -euo pipefail
cd "$(dirname "$0")"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cat > "$tmp/torus.yaml" <<YAML
pcflow: 1
nodes:
  torus: { type: Sample, params: { shape: torus, n: 3000, seed: 7 } }
  save: { type: WritePoints, in: { points: torus }, params: { path: "$tmp/torus.xyz" } }
YAML
../../../build/pcflow run "$tmp/torus.yaml" --no-cache --progress none -q
awk '{ printf "%.6f %.6f %.6f\n", $1, $2, $3 }' "$tmp/torus.xyz" > torus.xyz
awk '{ printf "%.6f %.6f %.6f\n", $4, $5, $6 }' "$tmp/torus.xyz" > torus.normals
awk -v n=25 'BEGIN {
  faces = 0
  for (j = 0; j < n - 1; ++j) for (i = 0; i < n - 1; ++i) if (!(i >= 10 && i < 15 && j >= 10 && j < 15)) faces += 2
  print "OFF"; print n * n, faces, 0
  for (j = 0; j < n; ++j) for (i = 0; i < n; ++i) {
    x = -1 + 2 * i / (n - 1); y = -1 + 2 * j / (n - 1)
    printf "%.6f %.6f %.6f\n", x, y, 0.2 * cos(5 * x) * cos(5 * y)
  }
  for (j = 0; j < n - 1; ++j) for (i = 0; i < n - 1; ++i) {
    if (i >= 10 && i < 15 && j >= 10 && j < 15) continue
    a = j * n + i
    print 3, a, a + 1, a + n + 1
    print 3, a, a + n + 1, a + n
  }
}' > wave-hole.off
# torus-holes.xyz: 8000 points of a torus (seed 11) without three balls, of
# radius 0.2, 0.15 and 0.12 (about 5, 4 and 3 spacings): the holes
# pipelines/fill-holes.yaml fills by default.
cat > "$tmp/torus8k.yaml" <<YAML
pcflow: 1
nodes:
  torus: { type: Sample, params: { shape: torus, n: 8000, seed: 11 } }
  save: { type: WritePoints, in: { points: torus }, params: { path: "$tmp/torus8k.xyz" } }
YAML
../../../build/pcflow run "$tmp/torus8k.yaml" --no-cache --progress none -q
awk 'function out(x, y, z, cx, cy, cz, r) { return (x - cx)^2 + (y - cy)^2 + (z - cz)^2 < r * r }
  !(out($1, $2, $3, 1.35, 0, 0, 0.2) || out($1, $2, $3, 0, 1, 0.35, 0.15) || out($1, $2, $3, -0.65, 0, 0, 0.12)) {
    printf "%.6f %.6f %.6f\n", $1, $2, $3 }' "$tmp/torus8k.xyz" > torus-holes.xyz
