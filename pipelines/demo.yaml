# The demo: normals of a noisy torus by PCA over 16 nearest neighbors,
# scored against the exact normals. Runs on built-in synthetic data.
pcflow: 1
name: demo
description: PCA normals of a noisy torus, compared with the exact normals
params:
  n: { default: 20000, doc: number of points sampled on the torus }
  noise: { default: 0.002, doc: "position noise, as a fraction of the bounding-box diagonal" }
  out: { default: out/demo, doc: folder for the outputs }
nodes:
  sample:
    type: Sample
    params: { shape: torus, n: "${n}", seed: 1 }
  noisy:
    type: AddNoise
    in: { points: sample }
    params: { position_sigma: "${noise}", seed: 2 }
  knn:
    type: KNN
    in: { points: noisy }
    params: { k: 16 }
  pca:
    type: PCAFrame
    in: { points: noisy, neighbors: knn }
  # Compare scores what PCAFrame adds (normal) against Sample's truth.normal
  errors:
    type: Compare
    in: { estimate: pca.points, truth: sample }
  table:
    type: WriteTable
    in: { table: errors }
    params: { path: "${out}/errors.md" }
  save:
    type: WritePoints
    in: { points: pca.points }
    params: { path: "${out}/normals.ply" }
  picture:
    type: Render
    in: { points: pca.points }
    params: { path: "${out}/normals.png", color: normal, title: "PCA normals, k = 16" }
