pcflow: 1
name: HoleDetect
description: "The shipped torus with three holes (docs/examples/data/torus-holes.xyz): each rim HoleDetect finds, coloured by its hole_id (0 off the rims)"
params:
  picture: { default: out/examples/HoleDetect.png, doc: the picture }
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
  picture:
    type: Render
    in: { points: detect.points }
    params: { path: "${picture}", color: hole_id, range: [0, 3], view: [30, 40], size: [640, 480] }
