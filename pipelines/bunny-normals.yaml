# PCA normals of the 100k-point Stanford bunny (Boulch & Marlet 2016),
# compared sign-free with the ground-truth normals of the mesh it was
# sampled from. Needs ../shared/data (pass --set data=FOLDER elsewhere).
pcflow: 1
name: bunny-normals
description: PCA normals of bunny100k against its ground-truth normals
params:
  data: { default: ../shared/data, doc: folder holding bunny100k.xyz and bunny100k.normals }
  k: { default: 16, doc: neighbors per PCA fit }
  out: { default: out/bunny-normals, doc: folder for the outputs }
nodes:
  raw:
    type: ReadPoints
    params: { path: "${data}/bunny100k.xyz" }
  truth:
    type: AttachColumns
    in: { points: raw }
    params: { path: "${data}/bunny100k.normals", columns: [nx, ny, nz] }
  knn:
    type: KNN
    in: { points: raw }
    params: { k: "${k}" }
  pca:
    type: PCAFrame
    in: { points: raw, neighbors: knn }
  errors:
    type: Compare
    in: { estimate: pca.points, truth: truth }
    params: { columns: [normal] }
  table:
    type: WriteTable
    in: { table: errors }
    params: { path: "${out}/errors.md" }
  save:
    type: WritePoints
    in: { points: pca.points }
    params: { path: "${out}/normals.ply" }
