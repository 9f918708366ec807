# From a raw scan to a surface: denoise it (RobustDenoise, Mederos et al.),
# mesh it at a coarse scale and carry the mesh back (MCMStep, BallPivot,
# BackTrack: Digne et al.), then fill the mesh's holes with new points on
# the MLS surface about them (HoleDetect on the mesh's boundary loops,
# MLSHoleFill). Writes the mesh, the points with the new ones, and the holes.
#   pcflow run pipelines/scan-to-surface.yaml --set input=../shared/data/bun000.ply --set output=out/bun000-surface
pcflow: 1
name: scan-to-surface
description: Denoise, mesh and fill a raw scan (RobustDenoise, MCMStep, BallPivot, BackTrack, HoleDetect, MLSHoleFill)
params:
  input: { default: docs/examples/data/torus-holes.xyz, doc: the raw point file }
  output: { default: out/scan-to-surface, doc: "the folder for mesh.ply, filled.ply and holes.md" }
  max_hole_diameter: { default: auto, doc: "wider loops are borders (auto: a third of the bounding-box diagonal)" }
nodes:
  read:
    type: ReadPoints
    params: { path: "${input}" }
  grown:
    type: RadiusGraph
    in: { points: read }
    params: { radius: 2 spacing, mode: grown, k_seed: 8, max_neighbors: 64 }
  denoised:
    type: RobustDenoise
    in: { points: read, neighbors: grown }
    params: { max_neighbors: 64 }
  smooth:
    type: MCMStep
    in: { points: denoised }
  knn:
    type: KNN
    in: { points: smooth.points }
    params: { k: 16 }
  pca:
    type: PCAFrame
    in: { points: smooth.points, neighbors: knn }
  orient:
    type: OrientNormals
    in: { points: pca.points, neighbors: knn }
  mesh:
    type: BallPivot
    in: { points: orient }
  back:
    type: BackTrack
    in: { mesh: mesh.mesh, trajectory: smooth.trajectory }
  detect:
    type: HoleDetect
    in: { mesh: back }
    params: { max_hole_diameter: "${max_hole_diameter}" }
  near:
    type: KNN
    in: { points: detect.points }
    params: { k: 32 }
  fill:
    type: MLSHoleFill
    in: { points: detect.points, neighbors: near }
    params: { ring_width: 4 spacing }
  write_mesh:
    type: WriteMesh
    in: { mesh: back }
    params: { path: "${output}/mesh.ply" }
  write_points:
    type: WritePoints
    in: { points: fill.points }
    params: { path: "${output}/filled.ply" }
  table:
    type: WriteTable
    in: { table: fill.holes }
    params: { path: "${output}/holes.md" }
