pcflow: 1
name: KNN
description: "PCA normals of a noisy wave from its 16 nearest neighbors, as a normal map"
params:
  picture: { default: out/examples/KNN.png, doc: the picture }
nodes:
  wave:
    type: Sample
    params: { shape: wave2, n: 30000, seed: 1 }
  noisy:
    type: AddNoise
    in: { points: wave }
    params: { position_sigma: 0.002, seed: 2 }
  knn:
    type: KNN
    in: { points: noisy }
    params: { k: 16 }
  pca:
    type: PCAFrame
    in: { points: noisy, neighbors: knn }
  picture:
    type: Render
    in: { points: pca.points }
    params: { path: "${picture}", color: normal, size: [640, 480] }
