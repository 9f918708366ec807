pcflow: 1
name: ReadMesh
description: "A height-field mesh with a hole, read from OFF: the hole's and the border's edges in red"
params:
  picture: { default: out/examples/ReadMesh.png, doc: the picture }
nodes:
  mesh:
    type: ReadMesh
    params: { path: docs/examples/data/wave-hole.off }
  picture:
    type: Render
    in: { mesh: mesh }
    params: { path: "${picture}", wireframe: true, size: [640, 480] }
