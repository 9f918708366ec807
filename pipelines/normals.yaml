# Oriented normals for a scan: PCA over the k nearest neighbors, then
# consistent signs along a minimum spanning tree (or toward a viewpoint).
#   pcflow run pipelines/normals.yaml --set input=../shared/data/bun000.ply --set output=out/bun000-normals.ply
pcflow: 1
name: normals
description: PCA normals over k nearest neighbors, oriented by OrientNormals
params:
  input: { default: docs/examples/data/torus.xyz, doc: the point file to read }
  output: { default: out/normals/normals.ply, doc: "the PLY to write, with nx ny nz" }
  k: { default: 16, doc: neighbors per point }
  method: { default: mst, doc: "OrientNormals method: mst or viewpoint" }
nodes:
  read:
    type: ReadPoints
    params: { path: "${input}" }
  knn:
    type: KNN
    in: { points: read }
    params: { k: "${k}" }
  pca:
    type: PCAFrame
    in: { points: read, neighbors: knn }
  orient:
    type: OrientNormals
    in: { points: pca.points, neighbors: knn }
    params: { method: "${method}" }
  write:
    type: WritePoints
    in: { points: orient }
    params: { path: "${output}" }
