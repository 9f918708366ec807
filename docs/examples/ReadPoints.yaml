pcflow: 1
name: ReadPoints
description: "3000 torus points read from an XYZ file, drawn with eye-dome lighting (no normals)"
params:
  picture: { default: out/examples/ReadPoints.png, doc: the picture }
nodes:
  scan:
    type: ReadPoints
    params: { path: docs/examples/data/torus.xyz }
  picture:
    type: Render
    in: { points: scan }
    params: { path: "${picture}", size: [640, 480] }
