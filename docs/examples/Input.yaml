pcflow: 1
name: Input
description: "A cloud handed in by the host (here --input), with PCA normals lit"
params:
  picture: { default: out/examples/Input.png, doc: the picture }
nodes:
  cloud:
    type: Input
  knn:
    type: KNN
    in: { points: cloud }
  pca:
    type: PCAFrame
    in: { points: cloud, neighbors: knn }
  picture:
    type: Render
    in: { points: pca.points }
    params: { path: "${picture}", size: [640, 480] }
