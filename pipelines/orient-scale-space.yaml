# Oriented normals for a noisy scan by scale space (Digne et al.): PCA normals
# over the k nearest neighbors, signs found on a copy smoothed by mean
# curvature motion and carried back.
#   pcflow run pipelines/orient-scale-space.yaml --set input=../shared/data/room_scan1.pcd
pcflow: 1
name: orient-scale-space
description: PCA normals oriented by scale-space propagation (Digne et al. Algorithms 1 and 2)
params:
  input: { default: docs/examples/data/torus.xyz, doc: the point file to read }
  output: { default: out/orient-scale-space/normals.ply, doc: "the PLY to write, with nx ny nz" }
  k: { default: 16, doc: neighbors per point for the PCA normals }
  radius: { default: auto, doc: "smoothing and propagation radius (auto: about 60 points)" }
  iterations: { default: 4, doc: mean curvature motion steps }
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
    in: { points: pca.points }
    params: { method: scale_space, radius: "${radius}", iterations: "${iterations}" }
  write:
    type: WritePoints
    in: { points: orient }
    params: { path: "${output}" }
