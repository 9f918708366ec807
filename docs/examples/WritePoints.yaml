pcflow: 1
name: WritePoints
description: "A sampled ellipsoid saved as binary PLY with its exact normals and curvatures (truth.*); the picture shows truth.kmax"
params:
  picture: { default: out/examples/WritePoints.png, doc: the picture }
  out: { default: out/examples/points, doc: folder for the PLY }
nodes:
  ellipsoid:
    type: Sample
    params: { shape: ellipsoid, n: 20000, seed: 1 }
  save:
    type: WritePoints
    in: { points: ellipsoid }
    params: { path: "${out}/ellipsoid.ply" }
  picture:
    type: Render
    in: { points: ellipsoid }
    params: { path: "${picture}", color: truth.kmax, size: [640, 480] }
