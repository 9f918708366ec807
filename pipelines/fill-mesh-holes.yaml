# Fill the holes of a triangle mesh with new points: the mesh sampled
# uniformly by area (Sample, normals from its triangles' winding), the holes
# found and filled as in fill-holes.yaml. A coarse mesh's holes are a few of
# its edges wide, too narrow for the fits about them; its samples give the
# hole the density of a scan. (HoleDetect also reads a mesh's own boundary
# loops: wire `mesh:` instead of `points:` and `neighbors:`.)
#   pcflow run pipelines/fill-mesh-holes.yaml --set input=../shared/data/bun_zipper_res3.ply --set output=out/bunny-bottom.ply
pcflow: 1
name: fill-mesh-holes
description: Hole filling of a mesh by MLS on its samples (Sample, HoleDetect, MLSHoleFill)
params:
  input: { default: docs/examples/data/wave-hole.off, doc: "the mesh (.ply, .off, .obj, .stl)" }
  output: { default: out/fill-mesh-holes/filled.ply, doc: "the samples and the new points, `filled` 1 on those" }
  holes: { default: out/fill-mesh-holes/holes.md, doc: "one row per hole: its size, the points added, why not filled" }
  n: { default: 40000, doc: the samples of the mesh }
  max_hole_diameter: { default: auto, doc: "wider rims are borders, not holes (auto: a third of the bounding-box diagonal)" }
  ring_width: { default: 10 spacing, doc: the ring parameterized about each hole }
nodes:
  read:
    type: ReadMesh
    params: { path: "${input}" }
  sample:
    type: Sample
    in: { mesh: read }
    params: { shape: mesh, n: "${n}", seed: 1 }
  knn:
    type: KNN
    in: { points: sample }
    params: { k: 32 }
  detect:
    type: HoleDetect
    in: { points: sample, neighbors: knn }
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
