pcflow: 1
name: CurvatureEstimator
description: "Mean curvature of a torus from a degree-4 jet over 40 neighbors: 1.8 on the outer equator, 0.66 on the inner one, as (1/r + cos v / (R + r cos v)) / 2 says"
params:
  picture: { default: out/examples/CurvatureEstimator.png, doc: the picture }
nodes:
  torus:
    type: Sample
    params: { shape: torus, n: 30000, seed: 1 }
  knn:
    type: KNN
    in: { points: torus }
    params: { k: 40 }
  curvature:
    type: CurvatureEstimator
    in: { points: torus, neighbors: knn }
    params: { method: Jet, degree: 4 }
  picture:
    type: Render
    in: { points: curvature }
    params: { path: "${picture}", color: mean_curvature, colormap: coolwarm, size: [640, 480] }
