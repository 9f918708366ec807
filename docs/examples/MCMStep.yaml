pcflow: 1
name: MCMStep
description: "A noisy torus after 4 steps of mean curvature motion, coloured by the mean curvature its last step measured (Theorem 2): highest on the outer equator (about 1.8), lowest on the inner one (about 0.7)"
params:
  picture: { default: out/examples/MCMStep.png, doc: the picture }
nodes:
  torus:
    type: Sample
    params: { shape: torus, n: 30000, seed: 1 }
  noisy:
    type: AddNoise
    in: { points: torus }
    params: { position_sigma: 0.002, seed: 2 }
  smooth:
    type: MCMStep
    in: { points: noisy }
  picture:
    type: Render
    in: { points: smooth.points }
    params: { path: "${picture}", color: mean_curvature, colormap: coolwarm, size: [640, 480] }
