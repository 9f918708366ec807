pcflow: 1
name: BallPivot
description: "Ball pivoting on the smoothed points of a noisy wave (Sample's wave2) with oriented PCA normals: the mesh, its border in red"
params:
  picture: { default: out/examples/BallPivot.png, doc: the picture }
nodes:
  wave:
    type: Sample
    params: { shape: wave2, n: 20000, seed: 1 }
  noisy:
    type: AddNoise
    in: { points: wave }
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
  picture:
    type: Render
    in: { mesh: mesh.mesh }
    params: { path: "${picture}", size: [640, 480] }
