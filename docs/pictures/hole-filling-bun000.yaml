# The pictures of docs/hole-filling.md for the raw range scan bun000
# (Stanford): pipelines/fill-holes.yaml with its defaults, and a close-up of
# its two scanner holes at the neck before and after, the new points in
# their own colour (`filled` 1).
#   pcflow run docs/pictures/hole-filling-bun000.yaml
pcflow: 1
name: hole-filling-bun000
description: bun000's scanner holes, before and after MLSHoleFill
params:
  data: { default: ../shared/data, doc: folder holding bun000.ply }
  out: { default: docs/images, doc: folder for the pictures }
  view: { default: top, doc: "the scanner's view: bun000 looks along -z" }
  close_view: { default: [20, 50], doc: "the close-up: azimuth and elevation, degrees" }
nodes:
  raw:
    type: ReadPoints
    params: { path: "${data}/bun000.ply" }
  knn:
    type: KNN
    in: { points: raw }
    params: { k: 32 }
  pca:
    type: PCAFrame
    in: { points: raw, neighbors: knn }
  orient:
    type: OrientNormals
    in: { points: pca.points, neighbors: knn }
  detect:
    type: HoleDetect
    in: { points: orient, neighbors: knn }
  fill:
    type: MLSHoleFill
    in: { points: detect.points, neighbors: knn }
  before_close:
    type: Crop
    in: { points: detect.points }
    params: { shape: ball, center: [-0.0045, 0.1005, 0.0464], radius: 0.012 }
  after_close:
    type: Crop
    in: { points: fill.points }
    params: { shape: ball, center: [-0.0045, 0.1005, 0.0464], radius: 0.012 }
  whole:
    type: Render
    in: { points: fill.points }
    params: { path: "${out}/hole-filling-bun000.png", view: "${view}", size: [800, 800], color: filled, title: "bun000 after MLSHoleFill: new points in yellow" }
  before:
    type: Render
    in: { points: before_close }
    params: { path: "${out}/hole-filling-bun000-before.png", view: "${close_view}", size: [600, 600], splat: 1 spacing, color: boundary, title: "before: rims (HoleDetect) in yellow" }
  after:
    type: Render
    in: { points: after_close }
    params: { path: "${out}/hole-filling-bun000-after.png", view: "${close_view}", size: [600, 600], splat: 1 spacing, color: filled, title: "after: the new points in yellow" }
