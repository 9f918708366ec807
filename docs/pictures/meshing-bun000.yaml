# The pictures of docs/meshing.md for the raw range scan bun000 (Stanford):
# the mesh pipelines/scale-space-mesh.yaml makes with its defaults, carried
# back to the raw points, and the direct ball-pivoting mesh of the same
# points (pipelines/ball-pivot.yaml), shaded, the edges of holes and
# borders in red.
#   pcflow run docs/pictures/meshing-bun000.yaml
pcflow: 1
name: meshing-bun000
description: bun000 meshed by scale space and directly
params:
  data: { default: ../shared/data, doc: folder holding bun000.ply }
  out: { default: docs/images, doc: folder for the pictures }
  view: { default: top, doc: "the scanner's view: bun000 looks along -z" }
nodes:
  raw:
    type: ReadPoints
    params: { path: "${data}/bun000.ply" }
  smooth:
    type: MCMStep
    in: { points: raw }
  knn:
    type: KNN
    in: { points: smooth.points }
    params: { k: 16 }
  pca:
    type: PCAFrame
    in: { points: smooth.points, neighbors: knn }
  orient:
    type: OrientNormals
    in: { points: pca.points, neighbors: knn }
  mesh:
    type: BallPivot
    in: { points: orient }
  back:
    type: BackTrack
    in: { mesh: mesh.mesh, trajectory: smooth.trajectory }
  knn_raw:
    type: KNN
    in: { points: raw }
    params: { k: 16 }
  pca_raw:
    type: PCAFrame
    in: { points: raw, neighbors: knn_raw }
  orient_raw:
    type: OrientNormals
    in: { points: pca_raw.points, neighbors: knn_raw }
  direct:
    type: BallPivot
    in: { points: orient_raw }
  scale_space:
    type: Render
    in: { mesh: back }
    params: { path: "${out}/meshing-bun000-scale-space.png", view: "${view}", size: [800, 800], title: "scale-space mesh, back on the raw points" }
  coarse:
    type: Render
    in: { mesh: mesh.mesh }
    params: { path: "${out}/meshing-bun000-coarse.png", view: "${view}", size: [800, 800], title: "the same mesh at the coarse scale (4 MCM steps)" }
  direct_picture:
    type: Render
    in: { mesh: direct.mesh }
    params: { path: "${out}/meshing-bun000-direct.png", view: "${view}", size: [800, 800], title: "direct ball pivoting of the raw points" }
