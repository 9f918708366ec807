// ReadMesh: a triangle mesh from a PLY, OFF or OBJ file with faces.
#include "pcflow/geometry/io/mesh_file.hpp"
#include "pcflow/geometry/io/read_points.hpp"
#include "pcflow/graph/mesh.hpp"
#include "pcflow/nodes/node_list.hpp"

namespace pcflow::nodes {

static NodeSpec readMeshSpec() {
  return NodeSpec("ReadMesh", "Read a triangle mesh: PLY, OFF or OBJ with faces")
      .category("sources")
      .version(2)
      .output("mesh", typeOf<Mesh>(),
              {.adds = {std::string(Mesh::kOrigin)},
               .doc = "vertices in file order, each vertex property as a vertex column; polygons fanned into "
                      "triangles"})
      .param(Param::inputPath("path").doc("the file; relative paths start from the working directory"))
      .probeColumns("mesh",
                    [](const ParamValues& params, const auto&) -> std::optional<std::vector<std::string>> {
                      return probeColumns(std::get<std::string>(params.at("path")));
                    })
      .doc("Vertex properties become vertex columns named as ReadPoints names them (`nx ny nz` -> `normal`, "
           "`red green blue` -> `color`). The vertex column `origin` is the file's own `origin` property when it "
           "has one (it must hold indices: integers >= 0), else each vertex's index in the file. A face that would "
           "make the mesh non-manifold (a third face on an edge, an orientation flipped against its neighbour) is "
           "kept on copies of its vertices, as OpenMesh's readers do; the copies take the columns of the vertex "
           "they copy, `origin` included. Faces with a repeated corner are dropped. Both are counted in a "
           "warning.");
}

// The file's `origin` property as indices, in whatever integer-valued type
// the file stores it (a PLY `uint` reads as f64).
static std::vector<Index> fileOrigin(const ColumnData& column, const std::string& path) {
  if (column.width != 1)
    throw std::runtime_error("'" + path + "': the vertex property 'origin' has " + std::to_string(column.width) +
                             " components, not 1");
  std::vector<Index> origin(column.values.size());
  for (std::size_t v = 0; v < origin.size(); ++v) {
    const double index = column.values.at(v);
    if (!(index >= 0) || !fitsColumnType(index, ColumnType::i32))
      throw std::runtime_error("'" + path + "': vertex " + std::to_string(v) + " has origin " +
                               std::to_string(index) + ", not a point index");
    origin[v] = static_cast<Index>(index);
  }
  return origin;
}

static void runReadMesh(NodeContext& context) {
  const std::string& path = context.text("path");
  TriangleMesh file = readMesh(path);
  for (const auto& warning : file.warnings) context.warn(warning);
  MeshBuildOptions options{.nonManifold = Mesh::NonManifold::duplicateVertices};
  for (auto& column : file.vertexColumns) {
    if (column.name == Mesh::kOrigin)
      options.origin = fileOrigin(column, path);
    else
      options.vertexColumns.push_back(Column::fromValues(std::move(column.name), column.width, std::move(column.values)));
  }
  if (options.origin.empty()) {
    options.origin.resize(file.vertices.size());
    for (std::size_t v = 0; v < options.origin.size(); ++v) options.origin[v] = static_cast<Index>(v);
  }
  std::size_t duplicated = 0;
  Mesh mesh = Mesh::fromArrays(file.vertices, file.triangles, std::move(options), &duplicated);
  if (duplicated)
    context.warn(std::to_string(duplicated) + " of " + std::to_string(file.triangles.size()) +
                 " triangles would make the mesh non-manifold: they are kept on copies of their vertices");
  context.note("faces", std::to_string(mesh.faceCount()));
  context.set("mesh", std::move(mesh));
}

void addReadMesh(Registry& registry) { registry.add(readMeshSpec(), runReadMesh); }

}  // namespace pcflow::nodes
