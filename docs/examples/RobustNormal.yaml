pcflow: 1
name: RobustNormal
description: "Robust normals of a noisy trench (Sample's sharp shape) as a normal map: the floor and the walls keep their own normals up to the folds"
params:
  picture: { default: out/examples/RobustNormal.png, doc: the picture }
nodes:
  crease:
    type: Sample
    params: { shape: sharp, n: 30000, seed: 1 }
  noisy:
    type: AddNoise
    in: { points: crease }
    params: { position_sigma: 0.1 spacing, seed: 2 }
  grown:
    type: RadiusGraph
    in: { points: noisy }
    params: { radius: 3 spacing, mode: grown, k_seed: 8 }
  robust:
    type: RobustNormal
    in: { points: noisy, neighbors: grown }
    params: { sigma_g: 0.25 spacing, sigma_w: 3 spacing }
  picture:
    type: Render
    in: { points: robust }
    params: { path: "${picture}", color: normal, size: [640, 480] }
