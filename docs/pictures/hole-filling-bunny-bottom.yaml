# The pictures of docs/hole-filling.md for the bunny mesh bun_zipper_res3
# (Stanford): its bottom, open where the turntable stood, sampled and filled
# by pipelines/fill-mesh-holes.yaml, before (rims in yellow) and after (the
# new points in yellow). The bunny is y-up: the front view, along +y, looks
# at its bottom.
#   pcflow run docs/pictures/hole-filling-bunny-bottom.yaml
pcflow: 1
name: hole-filling-bunny-bottom
description: The bunny mesh's bottom holes, before and after MLSHoleFill
params:
  data: { default: ../shared/data, doc: folder holding bun_zipper_res3.ply }
  out: { default: docs/images, doc: folder for the pictures }
nodes:
  read:
    type: ReadMesh
    params: { path: "${data}/bun_zipper_res3.ply" }
  sample:
    type: Sample
    in: { mesh: read }
    params: { shape: mesh, n: 40000, seed: 1 }
  knn:
    type: KNN
    in: { points: sample }
    params: { k: 32 }
  detect:
    type: HoleDetect
    in: { points: sample, neighbors: knn }
  fill:
    type: MLSHoleFill
    in: { points: detect.points, neighbors: knn }
  before:
    type: Render
    in: { points: detect.points }
    params: { path: "${out}/hole-filling-bunny-bottom-before.png", view: front, size: [600, 500], splat: 1.5 spacing, color: boundary, title: "the bunny's bottom: rims (HoleDetect) in yellow" }
  after:
    type: Render
    in: { points: fill.points }
    params: { path: "${out}/hole-filling-bunny-bottom-after.png", view: front, size: [600, 500], splat: 1.5 spacing, color: filled, title: "after MLSHoleFill: the new points in yellow" }
