# The pictures of docs/denoising.md for the raw range scan bun000 (Stanford):
# the scan, and the same after pipelines/denoise.yaml's defaults, both shaded
# by PCA normals over 16 neighbors (so the shading shows what the positions
# did), then the denoised points coloured by their displacement.
#   pcflow run docs/pictures/denoising-bun000.yaml
pcflow: 1
name: denoising-bun000
description: bun000 before and after RobustDenoise's defaults
params:
  data: { default: ../shared/data, doc: folder holding bun000.ply }
  out: { default: docs/images, doc: folder for the pictures }
  view: { default: top, doc: "the scanner's view: bun000 looks along -z" }
nodes:
  raw:
    type: ReadPoints
    params: { path: "${data}/bun000.ply" }
  knn:
    type: KNN
    in: { points: raw }
    params: { k: 16 }
  pca:
    type: PCAFrame
    in: { points: raw, neighbors: knn }
  grown:
    type: RadiusGraph
    in: { points: raw }
    params: { radius: 2 spacing, mode: grown, k_seed: 8, max_neighbors: 64 }
  denoised:
    type: RobustDenoise
    in: { points: raw, neighbors: grown }
  knn_after:
    type: KNN
    in: { points: denoised }
    params: { k: 16 }
  pca_after:
    type: PCAFrame
    in: { points: denoised, neighbors: knn_after }
  before:
    type: Render
    in: { points: pca.points }
    params: { path: "${out}/denoise-bun000-before.png", view: "${view}", size: [640, 560], title: "bun000 as scanned (PCA normals)" }
  after:
    type: Render
    in: { points: pca_after.points }
    params: { path: "${out}/denoise-bun000-after.png", view: "${view}", size: [640, 560], title: "after RobustDenoise, defaults (PCA normals)" }
  moved:
    type: Render
    in: { points: denoised }
    params: { path: "${out}/denoise-bun000-displacement.png", view: "${view}", size: [640, 560], color: displacement, colormap: coolwarm, title: "displacement along the normal" }
