# The pictures of docs/denoising.md for the fandisk CAD part (Hoppe): 100k
# points sampled on its triangles with noise of 0.5% of the diagonal, the
# same after RobustDenoise (defaults), both shaded by PCA normals over 16
# neighbors (so the shading shows what the positions did), and the denoised
# points coloured by their displacement.
#   pcflow run docs/pictures/denoising-fandisk.yaml
pcflow: 1
name: denoising-fandisk
description: a noisy fandisk before and after RobustDenoise
params:
  data: { default: ../shared/data, doc: folder holding fandisk.off }
  out: { default: docs/images, doc: folder for the pictures }
  noise: { default: 0.005 diagonal, doc: the noise's sigma }
  view: { default: [35, 25], doc: "azimuth and elevation, degrees" }
nodes:
  mesh:
    type: ReadMesh
    params: { path: "${data}/fandisk.off" }
  sample:
    type: Sample
    in: { mesh: mesh }
    params: { shape: mesh, n: 100000, seed: 1 }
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
  grown:
    type: RadiusGraph
    in: { points: noisy }
    params: { radius: 2 spacing, mode: grown, k_seed: 8, max_neighbors: 64 }
  denoised:
    type: RobustDenoise
    in: { points: noisy, neighbors: grown }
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
    params: { path: "${out}/denoise-fandisk-before.png", view: "${view}", size: [640, 560], title: "fandisk, noise 0.5% of the diagonal (PCA normals)" }
  after:
    type: Render
    in: { points: pca_after.points }
    params: { path: "${out}/denoise-fandisk-after.png", view: "${view}", size: [640, 560], title: "after RobustDenoise, defaults (PCA normals)" }
  moved:
    type: Render
    in: { points: denoised }
    params: { path: "${out}/denoise-fandisk-displacement.png", view: "${view}", size: [640, 560], color: displacement, colormap: coolwarm, title: "displacement along the normal" }
