pcflow: 1
name: MLSHoleFill
description: "The shipped torus with three holes (docs/examples/data/torus-holes.xyz) filled by MLSHoleFill: the new points in yellow (filled 1)"
params:
  picture: { default: out/examples/MLSHoleFill.png, doc: the picture }
nodes:
  read:
    type: ReadPoints
    params: { path: docs/examples/data/torus-holes.xyz }
  knn:
    type: KNN
    in: { points: read }
    params: { k: 32 }
  pca:
    type: PCAFrame
    in: { points: read, neighbors: knn }
  orient:
    type: OrientNormals
    in: { points: pca.points, neighbors: knn }
  detect:
    type: HoleDetect
    in: { points: orient, neighbors: knn }
  fill:
    type: MLSHoleFill
    in: { points: detect.points, neighbors: knn }
  picture:
    type: Render
    in: { points: fill.points }
    params: { path: "${picture}", color: filled, view: [30, 40], size: [640, 480] }
