# Fill the holes of a scan with new points on its MLS surface: PCA normals
# over 32 neighbors, oriented along a spanning tree; boundary points by the
# largest angular gap of their neighbors, joined into rims (rims wider than
# max_hole_diameter are the scan's outer border and stay open); each hole's
# ring parameterized into the plane (FloaterParam's conformal map), sampled
# at the ring's density and lifted by bi-quadratic MLS fits.
#   pcflow run pipelines/fill-holes.yaml --set input=../shared/data/bun000.ply --set output=out/bun000-filled.ply
pcflow: 1
name: fill-holes
description: Hole filling by MLS over a meshless parameterization (HoleDetect, MLSHoleFill)
params:
  input: { default: docs/examples/data/torus-holes.xyz, doc: the point file to fill }
  output: { default: out/fill-holes/filled.ply, doc: "the points with the new ones, `filled` 1 on those" }
  holes: { default: out/fill-holes/holes.md, doc: "one row per hole: its size, the points added, why not filled" }
  max_hole_diameter: { default: auto, doc: "wider rims are borders, not holes (auto: a third of the bounding-box diagonal)" }
  ring_width: { default: 10 spacing, doc: "the ring parameterized about each hole (10 spacings: whole about the holes of a real scan, where the rim thins)" }
nodes:
  read:
    type: ReadPoints
    params: { path: "${input}" }
  knn:
    type: KNN
    in: { points: read }
    params: { k: 32 }
  pca:
    type: PCAFrame
    in: { points: read, neighbors: knn }
  orient:
    type: OrientNormals
    in: { points: pca.points, neighbors: knn }
  detect:
    type: HoleDetect
    in: { points: orient, neighbors: knn }
    params: { max_hole_diameter: "${max_hole_diameter}" }
  fill:
    type: MLSHoleFill
    in: { points: detect.points, neighbors: knn }
    params: { ring_width: "${ring_width}" }
  write:
    type: WritePoints
    in: { points: fill.points }
    params: { path: "${output}" }
  table:
    type: WriteTable
    in: { table: fill.holes }
    params: { path: "${holes}" }
