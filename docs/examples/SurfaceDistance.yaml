pcflow: 1
name: SurfaceDistance
description: "A noisy cube coloured by each point's exact distance to the true surface; Compare scores it and its PCA normals, also near the edges (the table)"
params:
  picture: { default: out/examples/SurfaceDistance.png, doc: the picture }
  out: { default: out/examples/surface-distance, doc: folder for the table }
nodes:
  cube:
    type: Sample
    params: { shape: cube, n: 30000, seed: 1 }
  noisy:
    type: AddNoise
    in: { points: cube }
    params: { position_sigma: 0.002, seed: 2 }
  knn:
    type: KNN
    in: { points: noisy }
  pca:
    type: PCAFrame
    in: { points: noisy, neighbors: knn }
  distance:
    type: SurfaceDistance
    in: { points: pca.points }
    params: { shape: cube }
  errors:
    type: Compare
    in: { estimate: distance, truth: cube }
    params: { columns: [normal], distance: surface_distance, near_edges: 2 spacing }
  table:
    type: WriteTable
    in: { table: errors }
    params: { path: "${out}/errors.md" }
  picture:
    type: Render
    in: { points: distance }
    params: { path: "${picture}", color: surface_distance, size: [640, 480] }
