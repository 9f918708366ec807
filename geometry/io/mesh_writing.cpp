#include "pcflow/geometry/io/mesh_writing.hpp"

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "pcflow/geometry/io/format_error.hpp"

namespace pcflow {

namespace {

struct WriteTraits : public OpenMesh::DefaultTraits {
  using Point = OpenMesh::Vec3d;
  using Normal = OpenMesh::Vec3d;
  using Color = OpenMesh::Vec3uc;
};
using WriteMeshKernel = OpenMesh::TriMesh_ArrayKernelT<WriteTraits>;

const ColumnView* findColumn(const TriangleMeshView& mesh, const char* name) {
  for (const auto& column : mesh.vertexColumns)
    if (column.name == name && column.width == 3) return &column;
  return nullptr;
}

const char* extensionOf(MeshFormat format) {
  switch (format) {
    case MeshFormat::ply:
    case MeshFormat::ply_ascii: return "ply";
    case MeshFormat::off: return "off";
    case MeshFormat::obj: return "obj";
    case MeshFormat::stl: return "stl";
  }
  return "ply";
}

bool keeps(MeshFormat format, const std::string& column) {
  const auto kept = meshColumnsKept(format);
  return std::find(kept.begin(), kept.end(), column) != kept.end();
}

}  // namespace

std::vector<std::string> meshColumnsKept(MeshFormat format) {
  switch (format) {
    case MeshFormat::ply:
    case MeshFormat::ply_ascii:
    case MeshFormat::off: return {"color", "normal"};
    case MeshFormat::obj: return {"normal"};
    case MeshFormat::stl: return {};
  }
  return {};
}

CommittedFile writeMesh(const TriangleMeshView& mesh, const std::filesystem::path& file, MeshFormat format) {
  const std::string name = file.string();
  auto fail = [&](const std::string& why) { return FormatError(name, "cannot write '" + name + "': " + why); };
  WriteMeshKernel kernel;
  OpenMesh::IO::Options options;
  if (format == MeshFormat::ply || format == MeshFormat::stl) options += OpenMesh::IO::Options::Binary;
  for (const Vec3& vertex : mesh.vertices) kernel.add_vertex({vertex.x(), vertex.y(), vertex.z()});
  const std::size_t count = mesh.vertices.size();
  for (const auto& column : mesh.vertexColumns)
    if ((column.name == "normal" || column.name == "color") && column.rows != count)
      throw fail("the column '" + std::string(column.name) + "' has " + std::to_string(column.rows) + " rows for " +
                 std::to_string(count) + " vertices");
  if (const ColumnView* normal = findColumn(mesh, "normal"); normal && keeps(format, "normal")) {
    kernel.request_vertex_normals();
    options += OpenMesh::IO::Options::VertexNormal;
    for (std::size_t v = 0; v < count; ++v)
      kernel.set_normal(kernel.vertex_handle(static_cast<unsigned>(v)),
                        {normal->at(v, 0), normal->at(v, 1), normal->at(v, 2)});
  }
  if (const ColumnView* color = findColumn(mesh, "color"); color && keeps(format, "color")) {
    kernel.request_vertex_colors();
    options += OpenMesh::IO::Options::VertexColor;
    for (std::size_t v = 0; v < count; ++v) {
      WriteTraits::Color rgb(0, 0, 0);
      for (std::size_t c = 0; c < 3; ++c)
        rgb[c] = static_cast<unsigned char>(std::clamp(std::lround(color->at(v, static_cast<int>(c))), 0L, 255L));
      kernel.set_color(kernel.vertex_handle(static_cast<unsigned>(v)), rgb);
    }
  }
  for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
    const auto& triangle = mesh.triangles[f];
    std::array<WriteMeshKernel::VertexHandle, 3> corners;
    for (std::size_t c = 0; c < 3; ++c) {
      if (triangle[c] >= count)
        throw fail("triangle " + std::to_string(f) + " names vertex " + std::to_string(triangle[c]) + " of " +
                   std::to_string(count));
      corners[c] = kernel.vertex_handle(static_cast<unsigned>(triangle[c]));
    }
    if (!kernel.add_face(corners[0], corners[1], corners[2]).is_valid())
      throw fail("triangle " + std::to_string(f) + " would make the mesh non-manifold");
  }
  AtomicFile output(file);
  // max_digits10 significant digits read back as the same double
  if (!OpenMesh::IO::write_mesh(kernel, output.stream(), extensionOf(format), options,
                                std::numeric_limits<double>::max_digits10))
    throw fail("OpenMesh's " + std::string(extensionOf(format)) + " writer failed");
  return output.commit();
}

}  // namespace pcflow
