pcflow: 1
name: RadiusGraph
description: "PCA normals of a noisy wave over grown neighborhoods of about 30 points (radius auto), as a normal map"
params:
  picture: { default: out/examples/RadiusGraph.png, doc: the picture }
nodes:
  wave:
    type: Sample
    params: { shape: wave2, n: 30000, seed: 1 }
  noisy:
    type: AddNoise
    in: { points: wave }
    params: { position_sigma: 0.002, seed: 2 }
  neighborhoods:
    type: RadiusGraph
    in: { points: noisy }
    params: { radius: auto, target_neighbors: 30, mode: grown }
  pca:
    type: PCAFrame
    in: { points: noisy, neighbors: neighborhoods }
  picture:
    type: Render
    in: { points: pca.points }
    params: { path: "${picture}", color: normal, size: [640, 480] }
