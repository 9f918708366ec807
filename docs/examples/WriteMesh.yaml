pcflow: 1
name: WriteMesh
description: "A height-field mesh with a hole read from OFF and saved as binary PLY; the picture shows the mesh written"
params:
  picture: { default: out/examples/WriteMesh.png, doc: the picture }
  out: { default: out/examples/mesh, doc: folder for the PLY }
nodes:
  mesh:
    type: ReadMesh
    params: { path: docs/examples/data/wave-hole.off }
  save:
    type: WriteMesh
    in: { mesh: mesh }
    params: { path: "${out}/wave-hole.ply" }
  picture:
    type: Render
    in: { mesh: mesh }
    params: { path: "${picture}", wireframe: true, size: [640, 480] }
