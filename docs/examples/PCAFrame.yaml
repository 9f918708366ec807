pcflow: 1
name: PCAFrame
description: "Surface variation of a torus with slight noise over 40 neighbors: it grows with the curvature, highest on the inner ring"
params:
  picture: { default: out/examples/PCAFrame.png, doc: the picture }
nodes:
  torus:
    type: Sample
    params: { shape: torus, n: 30000, seed: 1 }
  noisy:
    type: AddNoise
    in: { points: torus }
    params: { position_sigma: 0.0003, seed: 2 }
  knn:
    type: KNN
    in: { points: noisy }
    params: { k: 40 }
  pca:
    type: PCAFrame
    in: { points: noisy, neighbors: knn }
  picture:
    type: Render
    in: { points: pca.points }
    params: { path: "${picture}", color: surface_variation, size: [640, 480] }
