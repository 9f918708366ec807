#include "pcflow/geometry/io/mesh_writing.hpp"

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>

#include <mutex>
#include <string>

#include "pcflow/geometry/io/format_error.hpp"
#include "pcflow/geometry/io/ply.hpp"
#include "pcflow/geometry/io/write_points.hpp"

namespace pcflow {

namespace {

using StlKernel = OpenMesh::TriMesh_ArrayKernelT<>;

const ColumnView* findNormal(const TriangleMeshView& mesh) {
  for (const auto& column : mesh.vertexColumns)
    if (column.name == "normal" && column.width == 3) return &column;
  return nullptr;
}

// OFF and OBJ, ascii: positions (and OBJ's `vn` normals) with 17
// significant digits, which read back as the same doubles.
std::string offText(const TriangleMeshView& mesh) {
  std::string text = "OFF\n" + std::to_string(mesh.vertices.size()) + " " + std::to_string(mesh.triangles.size()) +
                     " 0\n";
  for (const Vec3& v : mesh.vertices) {
    for (int c = 0; c < 3; ++c) {
      if (c) text += ' ';
      appendDecimal(text, v[c]);
    }
    text += '\n';
  }
  for (const auto& t : mesh.triangles)
    text += "3 " + std::to_string(t[0]) + " " + std::to_string(t[1]) + " " + std::to_string(t[2]) + "\n";
  return text;
}

std::string objText(const TriangleMeshView& mesh) {
  std::string text = "# written by pcflow\n";
  auto appendTriple = [&](const char* tag, double x, double y, double z) {
    text += tag;
    for (const double value : {x, y, z}) {
      text += ' ';
      appendDecimal(text, value);
    }
    text += '\n';
  };
  for (const Vec3& v : mesh.vertices) appendTriple("v", v.x(), v.y(), v.z());
  const ColumnView* normal = findNormal(mesh);
  if (normal)
    for (std::size_t v = 0; v < mesh.vertices.size(); ++v)
      appendTriple("vn", normal->at(v, 0), normal->at(v, 1), normal->at(v, 2));
  for (const auto& t : mesh.triangles) {
    text += 'f';
    for (const Index corner : t) {
      const std::string index = std::to_string(corner + 1);  // OBJ counts from 1
      text += ' ' + index + (normal ? "//" + index : "");
    }
    text += '\n';
  }
  return text;
}

// STL keeps float positions and facet normals only: OpenMesh's binary
// writer does it, from the triangles.
void writeStl(const TriangleMeshView& mesh, std::ostream& out, const std::string& name) {
  StlKernel kernel;
  for (const Vec3& v : mesh.vertices) kernel.add_vertex(StlKernel::Point(float(v.x()), float(v.y()), float(v.z())));
  for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
    const auto& t = mesh.triangles[f];
    if (!kernel.add_face(kernel.vertex_handle(t[0]), kernel.vertex_handle(t[1]), kernel.vertex_handle(t[2])).is_valid())
      throw FormatError(name, "cannot write '" + name + "': triangle " + std::to_string(f) +
                                  " would make the mesh non-manifold, which STL through OpenMesh cannot hold");
  }
  // OpenMesh's STL writer announces itself on its log ("[STLWriter] : write binary file")
  static std::once_flag quiet;
  std::call_once(quiet, [] { omlog().disable(); });
  if (!OpenMesh::IO::write_mesh(kernel, out, "stl", OpenMesh::IO::Options::Binary))
    throw FormatError(name, "cannot write '" + name + "': OpenMesh's STL writer failed");
}

}  // namespace

bool meshFormatKeeps(MeshFormat format, const std::string& column, int width) {
  switch (format) {
    case MeshFormat::ply:
    case MeshFormat::ply_ascii: return true;
    case MeshFormat::obj: return column == "normal" && width == 3;
    case MeshFormat::off:
    case MeshFormat::stl: return false;
  }
  return false;
}

CommittedFile writeMesh(const TriangleMeshView& mesh, const std::filesystem::path& file, MeshFormat format) {
  const std::string name = file.string();
  const std::size_t count = mesh.vertices.size();
  for (std::size_t f = 0; f < mesh.triangles.size(); ++f)
    for (const Index corner : mesh.triangles[f])
      if (corner >= count)
        throw FormatError(name, "cannot write '" + name + "': triangle " + std::to_string(f) + " names vertex " +
                                    std::to_string(corner) + " of " + std::to_string(count));
  for (const auto& column : mesh.vertexColumns)
    if (column.rows != count)
      throw FormatError(name, "cannot write '" + name + "': the column '" + std::string(column.name) + "' has " +
                                  std::to_string(column.rows) + " rows for " + std::to_string(count) + " vertices");
  AtomicFile output(file);
  switch (format) {
    case MeshFormat::ply:
    case MeshFormat::ply_ascii: {
      const PointsView view{.positions = mesh.vertices, .columns = mesh.vertexColumns, .triangles = mesh.triangles};
      writePly(view, output.stream(), format == MeshFormat::ply ? PlyEncoding::binary_little_endian : PlyEncoding::ascii,
               name);
      break;
    }
    case MeshFormat::off: output.stream() << offText(mesh); break;
    case MeshFormat::obj: output.stream() << objText(mesh); break;
    case MeshFormat::stl: writeStl(mesh, output.stream(), name); break;
  }
  return output.commit();
}

}  // namespace pcflow
