# The picture of FloaterParam in docs/hole-filling.md: a patch of the raw
# range scan bun000 (Stanford; the hip, a ball of 2 cm), its border flagged
# by HoleDetect, and its uv disc (FloaterParam, shape-preserving weights),
# both coloured by the patch's normals (a normal map).
#   pcflow run docs/pictures/floater-bun000.yaml
pcflow: 1
name: floater-bun000
description: A patch of bun000 and its Floater parameterization, coloured alike
params:
  data: { default: ../shared/data, doc: folder holding bun000.ply }
  out: { default: docs/images, doc: folder for the pictures }
nodes:
  raw:
    type: ReadPoints
    params: { path: "${data}/bun000.ply" }
  patch:
    type: Crop
    in: { points: raw }
    params: { shape: ball, center: [-0.03, 0.12, 0.04], radius: 0.02 }
  knn:
    type: KNN
    in: { points: patch }
    params: { k: 32 }
  pca:
    type: PCAFrame
    in: { points: patch, neighbors: knn }
  border:
    type: HoleDetect
    in: { points: pca.points, neighbors: knn }
    params: { max_hole_diameter: 0.01 }
  param:
    type: FloaterParam
    in: { points: border.points, neighbors: knn }
  surface:
    type: Render
    in: { points: param.points }
    params: { path: "${out}/floater-bun000-patch.png", view: top, size: [500, 500], color: normal, title: "a patch of bun000, coloured by its normals" }
  disc:
    type: Render
    in: { points: param.disc }
    params: { path: "${out}/floater-bun000-disc.png", view: top, size: [500, 500], color: normal, title: "its uv disc (FloaterParam), coloured alike" }
