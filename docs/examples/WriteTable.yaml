pcflow: 1
name: WriteTable
description: "The normal errors of Compare written as CSV; the picture shows the estimated normals"
params:
  picture: { default: out/examples/WriteTable.png, doc: the picture }
  out: { default: out/examples/table, doc: folder for the table }
nodes:
  ellipsoid:
    type: Sample
    params: { shape: ellipsoid, n: 20000, seed: 1 }
  knn:
    type: KNN
    in: { points: ellipsoid }
  pca:
    type: PCAFrame
    in: { points: ellipsoid, neighbors: knn }
  errors:
    type: Compare
    in: { estimate: pca.points, truth: ellipsoid }
  table:
    type: WriteTable
    in: { table: errors }
    params: { path: "${out}/errors.csv" }
  picture:
    type: Render
    in: { points: pca.points }
    params: { path: "${picture}", color: normal, size: [640, 480] }
