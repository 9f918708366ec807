pcflow: 1
name: AddNoise
description: "A sphere with position noise of 0.5% of the diagonal and 3% outliers, coloured by the outlier flag"
params:
  picture: { default: out/examples/AddNoise.png, doc: the picture }
nodes:
  sphere:
    type: Sample
    params: { shape: sphere, n: 20000, seed: 1 }
  noisy:
    type: AddNoise
    in: { points: sphere }
    params: { position_sigma: 0.005, outlier_probability: 0.03, outlier_sigma: 0.05, seed: 2 }
  picture:
    type: Render
    in: { points: noisy }
    params: { path: "${picture}", color: outlier, size: [640, 480] }
