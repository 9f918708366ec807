pcflow: 1
name: Crop
description: "The points of a torus inside a ball of radius 0.6 about one side of its ring, the ball's rim (1 spacing deep) flagged as `boundary`"
params:
  picture: { default: out/examples/Crop.png, doc: the picture }
nodes:
  torus:
    type: Sample
    params: { shape: torus, n: 20000, seed: 1 }
  patch:
    type: Crop
    in: { points: torus }
    params: { shape: ball, center: [1, 0, 0], radius: 0.6, rim: 1 spacing }
  picture:
    type: Render
    in: { points: patch }
    params: { path: "${picture}", color: boundary, size: [640, 480] }
