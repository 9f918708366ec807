pcflow: 1
name: OrientNormals
description: "PCA normals of a torus oriented along a minimum spanning tree, coloured by their z component: up on top, down below, no speck of the wrong sign"
params:
  picture: { default: out/examples/OrientNormals.png, doc: the picture }
nodes:
  torus:
    type: Sample
    params: { shape: torus, n: 30000, seed: 1 }
  knn:
    type: KNN
    in: { points: torus }
  pca:
    type: PCAFrame
    in: { points: torus, neighbors: knn }
  orient:
    type: OrientNormals
    in: { points: pca.points, neighbors: knn }
    params: { method: mst }
  picture:
    type: Render
    in: { points: orient }
    params: { path: "${picture}", color: "normal[2]", colormap: coolwarm, size: [640, 480] }
