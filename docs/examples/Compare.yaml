pcflow: 1
name: Compare
description: "PCA normals of a noisy torus, scored against the exact ones (the table), shown as a normal map"
params:
  picture: { default: out/examples/Compare.png, doc: the picture }
  out: { default: out/examples/compare, doc: folder for the table }
nodes:
  torus:
    type: Sample
    params: { shape: torus, n: 20000, seed: 1 }
  noisy:
    type: AddNoise
    in: { points: torus }
    params: { position_sigma: 0.002, seed: 2 }
  knn:
    type: KNN
    in: { points: noisy }
  pca:
    type: PCAFrame
    in: { points: noisy, neighbors: knn }
  errors:
    type: Compare
    in: { estimate: pca.points, truth: torus }
  table:
    type: WriteTable
    in: { table: errors }
    params: { path: "${out}/errors.md" }
  picture:
    type: Render
    in: { points: pca.points }
    params: { path: "${picture}", color: normal, size: [640, 480] }
