pcflow: 1
name: BackTrack
description: "Scale-space meshing of a noisy torus: the mesh built after 4 MCMStep steps, carried back so that its vertices are the raw points (the raw noise shows in the shading)"
params:
  picture: { default: out/examples/BackTrack.png, doc: the picture }
nodes:
  torus:
    type: Sample
    params: { shape: torus, n: 20000, seed: 1 }
  noisy:
    type: AddNoise
    in: { points: torus }
    params: { position_sigma: 0.001, seed: 2 }
  smooth:
    type: MCMStep
    in: { points: noisy }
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
  picture:
    type: Render
    in: { mesh: back }
    params: { path: "${picture}", size: [640, 480] }
