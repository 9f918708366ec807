#include "pcflow/geometry/io/mesh_file.hpp"

#include "pcflow/geometry/io/format_error.hpp"
#include "pcflow/geometry/io/read_points.hpp"

namespace pcflow {

TriangleMesh readMesh(const std::filesystem::path& file) {
  PointTable table = readPoints(file);
  if (table.faceCount() == 0) throw FormatError(file.string(), "the file holds no faces");
  return triangulate(std::move(table));
}

TriangleMesh triangulate(PointTable table) {
  TriangleMesh mesh;
  mesh.vertices = std::move(table.positions);
  mesh.vertexColumns = std::move(table.columns);
  mesh.warnings = std::move(table.warnings);
  std::size_t degenerate = 0;
  for (std::size_t f = 0; f < table.faceCount(); ++f) {
    const std::size_t first = table.faceOffsets[f], size = table.faceOffsets[f + 1] - first;
    // polygons are fanned from their first corner
    for (std::size_t c = 1; c + 1 < size; ++c) {
      const std::array<Index, 3> triangle{table.faceIndices[first], table.faceIndices[first + c],
                                          table.faceIndices[first + c + 1]};
      if (triangle[0] == triangle[1] || triangle[1] == triangle[2] || triangle[0] == triangle[2]) {
        ++degenerate;
        continue;
      }
      mesh.triangles.push_back(triangle);
    }
  }
  if (degenerate)
    mesh.warnings.push_back("dropped " + std::to_string(degenerate) + " triangles with a repeated corner");
  return mesh;
}

}  // namespace pcflow
