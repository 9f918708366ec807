pcflow: 1
name: AttachColumns
description: "The same points with their normals attached from a separate file, lit by them"
params:
  picture: { default: out/examples/AttachColumns.png, doc: the picture }
nodes:
  scan:
    type: ReadPoints
    params: { path: docs/examples/data/torus.xyz }
  normals:
    type: AttachColumns
    in: { points: scan }
    params: { path: docs/examples/data/torus.normals, columns: [nx, ny, nz] }
  picture:
    type: Render
    in: { points: normals }
    params: { path: "${picture}", size: [640, 480] }
