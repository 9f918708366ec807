pcflow: 1
name: MLSProject
description: "A torus with noise of 0.001 diagonal, projected onto its MLS surface over 16 neighbors: each point's signed move along the outward normal, the noise it removes"
params:
  picture: { default: out/examples/MLSProject.png, doc: the picture }
nodes:
  torus:
    type: Sample
    params: { shape: torus, n: 30000, seed: 1 }
  noisy:
    type: AddNoise
    in: { points: torus }
    params: { position_sigma: 0.001, seed: 2 }
  knn:
    type: KNN
    in: { points: noisy }
    params: { k: 16 }
  mls:
    type: MLSProject
    in: { points: noisy, neighbors: knn }
  picture:
    type: Render
    in: { points: mls.points }
    params: { path: "${picture}", color: displacement, colormap: coolwarm, size: [640, 480] }
