# From a raw scan to a surface: denoise it (RobustDenoise, Mederos et al.),
# fill its holes with new points on the MLS surface about them (HoleDetect,
# MLSHoleFill), then mesh the whole at a coarse scale and carry the mesh back
# to the points (MCMStep, BallPivot, BackTrack: Digne et al.), so that the
# mesh closes over the filled holes. Filling before meshing: a ball-pivoting
# mesh's loops about a scanner's hole are the same rims, but its triangles
# would then have to be re-pivoted over the new points. Writes the mesh, the
# filled points and the holes.
#   pcflow run pipelines/scan-to-surface.yaml --set input=../shared/data/bun000.ply --set output=out/bun000-surface
pcflow: 1
name: scan-to-surface
description: Denoise, fill and mesh a raw scan (RobustDenoise, HoleDetect, MLSHoleFill, MCMStep, BallPivot, BackTrack)
params:
  input: { default: docs/examples/data/torus-holes.xyz, doc: the raw point file }
  output: { default: out/scan-to-surface, doc: "the folder for mesh.ply, filled.ply and holes.md" }
  max_hole_diameter: { default: auto, doc: "wider rims are borders (auto: a third of the bounding-box diagonal)" }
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
  knn:
    type: KNN
    in: { points: denoised }
    params: { k: 32 }
  pca:
    type: PCAFrame
    in: { points: denoised, neighbors: knn }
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
  smooth:
    type: MCMStep
    in: { points: fill.points }
  near:
    type: KNN
    in: { points: smooth.points }
    params: { k: 16 }
  frames:
    type: PCAFrame
    in: { points: smooth.points, neighbors: near }
  signed:
    type: OrientNormals
    in: { points: frames.points, neighbors: near }
  mesh:
    type: BallPivot
    in: { points: signed }
  back:
    type: BackTrack
    in: { mesh: mesh.mesh, trajectory: smooth.trajectory }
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
