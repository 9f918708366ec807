# Mesh a scan directly by ball pivoting (Bernardini et al. 1999): PCA normals
# oriented by a spanning tree, then the balls. The baseline the scale-space
# pipeline (scale-space-mesh.yaml) is measured against: on a noisy scan the
# ball catches on the noise.
#   pcflow run pipelines/ball-pivot.yaml --set input=../shared/data/bun000.ply --set output=out/bun000-bpa.ply
pcflow: 1
name: ball-pivot
description: Direct ball-pivoting mesh of a point set (PCAFrame, OrientNormals, BallPivot)
params:
  input: { default: docs/examples/data/torus.xyz, doc: the point file to mesh }
  output: { default: out/ball-pivot/mesh.ply, doc: "the mesh to write (.ply, .off, .obj, .stl)" }
  radii: { default: [auto], doc: "the ball radii (auto: 1.5 and 3 spacings)" }
  holes: { default: out/ball-pivot/holes.md, doc: "the boundary loops: edges, length, diameter" }
nodes:
  read:
    type: ReadPoints
    params: { path: "${input}" }
  knn:
    type: KNN
    in: { points: read }
    params: { k: 16 }
  pca:
    type: PCAFrame
    in: { points: read, neighbors: knn }
  orient:
    type: OrientNormals
    in: { points: pca.points, neighbors: knn }
  mesh:
    type: BallPivot
    in: { points: orient }
    params: { radii: "${radii}" }
  write:
    type: WriteMesh
    in: { mesh: mesh.mesh }
    params: { path: "${output}" }
  loops:
    type: WriteTable
    in: { table: mesh.holes }
    params: { path: "${holes}" }
