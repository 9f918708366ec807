// WriteMesh: a Mesh as PLY (binary or ascii), OFF, OBJ or STL through
// OpenMesh's writers; written to a temporary name and renamed when complete.
#include "pcflow/geometry/io/mesh_writing.hpp"

#include <algorithm>

#include "pcflow/graph/mesh.hpp"
#include "pcflow/nodes/node_list.hpp"
#include "pcflow/nodes/output_file.hpp"

namespace pcflow::nodes {

static NodeSpec writeMeshSpec() {
  return NodeSpec("WriteMesh", "Write a triangle mesh as PLY (binary or ascii), OFF, OBJ or STL")
      .category("sinks")
      .version(1)
      .input("mesh", typeOf<Mesh>())
      .param(Param::outputPath("path").doc("the file to write; its folder is created"))
      .param(Param::choice("format", {"auto", "ply", "ply_ascii", "off", "obj", "stl"}).def("auto").doc(
          "auto: from the extension (.ply binary, .off, .obj, .stl; another extension is an error)"))
      .doc("Vertices in the mesh's order and its triangles. What each format keeps of the vertex columns: PLY "
           "every one, in its own type (x y z as doubles; ReadMesh reads them back, `origin` included); OBJ "
           "`normal` (`vn` lines); OFF and STL none. Positions read back as the same doubles from PLY, OFF and "
           "OBJ (17 significant digits); STL is binary with float positions and facet normals. Columns a format "
           "does not keep, face columns included, are not written, and a warning names them. The file appears "
           "complete or not at all.");
}

static MeshFormat meshFormat(const std::string& format, const std::filesystem::path& path) {
  std::string name = format;
  if (format == "auto") {
    const std::string extension = lowercaseExtension(path);  // ".off", or empty
    name = extension.empty() ? "" : extension.substr(1);
    // a mesh written under a name nothing reads it back by is a trap (k.xyz, a file without extension)
    if (name != "ply" && name != "off" && name != "obj" && name != "stl")
      throw std::invalid_argument("'" + path.string() + "': " +
                                  (extension.empty() ? std::string("no extension") : "the extension '" + extension + "'") +
                                  " names no mesh format; use .ply, .off, .obj or .stl, or set `format`");
  }
  if (name == "off") return MeshFormat::off;
  if (name == "obj") return MeshFormat::obj;
  if (name == "stl") return MeshFormat::stl;
  if (name == "ply_ascii") return MeshFormat::ply_ascii;
  return MeshFormat::ply;
}

static void runWriteMesh(NodeContext& context) {
  const Mesh& mesh = context.in<Mesh>("mesh");
  const std::filesystem::path path = context.text("path");
  const MeshFormat format = meshFormat(context.text("format"), path);
  std::vector<std::string> dropped;
  TriangleMeshView view;
  const std::vector<Vec3> vertices = mesh.vertices();
  const std::vector<std::array<Index, 3>> triangles = mesh.triangles();
  view.vertices = vertices;
  view.triangles = triangles;
  for (const Column& column : mesh.vertexColumns()) {
    if (meshFormatKeeps(format, column.name(), column.width()))
      view.vertexColumns.push_back(column.view());
    else if (column.name() != Mesh::kOrigin)
      dropped.push_back(column.name());
  }
  for (const Column& column : mesh.faceColumns()) dropped.push_back("face " + column.name());
  if (!dropped.empty()) {
    std::string names;
    for (const auto& name : dropped) names += (names.empty() ? "" : ", ") + name;
    context.warn("this format does not keep these columns, they are not written: " + names);
  }
  context.throwIfCancelled();
  createOutputFolder(path);
  context.wrote(writeMesh(view, path, format));
}

void addWriteMesh(Registry& registry) { registry.add(writeMeshSpec(), runWriteMesh); }

}  // namespace pcflow::nodes
