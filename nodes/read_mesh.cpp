// ReadMesh: a triangle mesh from a PLY, OFF or OBJ file with faces.
#include "pcflow/geometry/io/mesh_file.hpp"

#include "pcflow/graph/mesh.hpp"
#include "pcflow/nodes/node_list.hpp"

namespace pcflow::nodes {

static NodeSpec readMeshSpec() {
  return NodeSpec("ReadMesh", "Read a triangle mesh: PLY, OFF or OBJ with faces")
      .category("sources")
      .version(1)
      .output("mesh", typeOf<Mesh>(), {.doc = "vertices in file order; polygons fanned into triangles"})
      .param(Param::inputPath("path").doc("the file; relative paths start from the working directory"))
      .doc("A face that would make the mesh non-manifold (a third face on an edge, an orientation flipped "
           "against its neighbour) is kept on copies of its vertices, as OpenMesh's readers do; the mesh's "
           "`origin` maps every vertex to its index in the file. Faces with a repeated corner are dropped. Both "
           "are counted in a warning.");
}

static void runReadMesh(NodeContext& context) {
  const TriangleMesh file = readMesh(context.text("path"));
  for (const auto& warning : file.warnings) context.warn(warning);
  std::size_t duplicated = 0;
  Mesh mesh = Mesh::fromArrays(file.vertices, file.triangles, {}, Mesh::NonManifold::duplicateVertices, &duplicated);
  if (duplicated)
    context.warn(std::to_string(duplicated) + " of " + std::to_string(file.triangles.size()) +
                 " triangles would make the mesh non-manifold: they are kept on copies of their vertices");
  context.note("faces", std::to_string(mesh.faceCount()));
  context.set("mesh", std::move(mesh));
}

void addReadMesh(Registry& registry) { registry.add(readMeshSpec(), runReadMesh); }

}  // namespace pcflow::nodes
