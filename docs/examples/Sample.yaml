pcflow: 1
name: Sample
description: "The exact mean curvature of a torus sampled by Sample (its truth.mean_curvature)"
params:
  picture: { default: out/examples/Sample.png, doc: the picture }
nodes:
  torus:
    type: Sample
    params: { shape: torus, n: 30000, seed: 1 }
  picture:
    type: Render
    in: { points: torus }
    params: { path: "${picture}", color: truth.mean_curvature, colormap: coolwarm, size: [640, 480] }
