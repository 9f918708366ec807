pcflow: 1
name: Render
description: "An ellipsoid's exact kmax (Sample's truth.kmax) from the front, with a title and a fixed colour range"
params:
  picture: { default: out/examples/Render.png, doc: the picture }
nodes:
  ellipsoid:
    type: Sample
    params: { shape: ellipsoid, n: 30000, seed: 1 }
  picture:
    type: Render
    in: { points: ellipsoid }
    params:
      path: "${picture}"
      color: truth.kmax
      range: [0, 3]
      view: front
      title: ellipsoid, exact kmax
      size: [640, 480]
