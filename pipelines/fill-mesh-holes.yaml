# Fill the holes of a triangle mesh with new points: its boundary loops are
# the rims (HoleDetect on the mesh), its vertices the points, normals from
# its triangles' winding; each hole filled as in fill-holes.yaml.
#   pcflow run pipelines/fill-mesh-holes.yaml --set input=../shared/data/bun_zipper_res3.ply --set output=out/bunny-bottom.ply
pcflow: 1
name: fill-mesh-holes
description: Hole filling of a mesh's boundary loops by MLS (HoleDetect on a mesh, MLSHoleFill)
params:
  input: { default: docs/examples/data/wave-hole.off, doc: "the mesh (.ply, .off, .obj, .stl)" }
  output: { default: out/fill-mesh-holes/filled.ply, doc: "the vertices and the new points, `filled` 1 on those" }
  holes: { default: out/fill-mesh-holes/holes.md, doc: "one row per hole: its size, the points added, why not filled" }
  max_hole_diameter: { default: auto, doc: "wider loops are borders, not holes (auto: a third of the bounding-box diagonal)" }
  ring_width: { default: 4 spacing, doc: "the ring parameterized about each hole (a mesh's loops are whole: 4 spacings are enough)" }
nodes:
  read:
    type: ReadMesh
    params: { path: "${input}" }
  detect:
    type: HoleDetect
    in: { mesh: read }
    params: { max_hole_diameter: "${max_hole_diameter}" }
  knn:
    type: KNN
    in: { points: detect.points }
    params: { k: 32 }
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
