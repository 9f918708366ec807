# Mesh a raw scan so that almost every raw point is a vertex (Digne, Morel et
# al. 2011, Algorithm 3): smooth the points by mean curvature motion, orient
# and mesh them at that coarse scale, where the surface is calm, then carry
# the mesh back to the raw points. Holes stay open and are listed.
#   pcflow run pipelines/scale-space-mesh.yaml --set input=../shared/data/bun000.ply --set output=out/bun000.ply
pcflow: 1
name: scale-space-mesh
description: Scale-space meshing of a raw point set (MCMStep, BallPivot, BackTrack)
params:
  input: { default: docs/examples/data/torus.xyz, doc: the point file to mesh }
  output: { default: out/scale-space-mesh/mesh.ply, doc: "the mesh to write (.ply, .off, .obj, .stl)" }
  radius: { default: auto, doc: "the smoothing radius r (auto: about 30 neighbors, §5)" }
  iterations: { default: 4, doc: "mean curvature motion steps (the paper: 4 were always enough)" }
  radii: { default: [auto], doc: "the ball radii (auto: 1.5 and 3 spacings of the smoothed points)" }
  holes: { default: out/scale-space-mesh/holes.md, doc: "the boundary loops: edges, length, diameter" }
nodes:
  read:
    type: ReadPoints
    params: { path: "${input}" }
  smooth:
    type: MCMStep
    in: { points: read }
    params: { radius: "${radius}", iterations: "${iterations}" }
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
    params: { radii: "${radii}" }
  back:
    type: BackTrack
    in: { mesh: mesh.mesh, trajectory: smooth.trajectory }
  write:
    type: WriteMesh
    in: { mesh: back }
    params: { path: "${output}" }
  loops:
    type: WriteTable
    in: { table: mesh.holes }
    params: { path: "${holes}" }
