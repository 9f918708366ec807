// Triangle meshes from point files that carry faces (PLY, OFF, OBJ), as
// plain arrays: the same readers as readPoints, so vertices keep the file's
// order and count, and their attributes (normals, colours, any other PLY
// vertex property) the columns readPoints gives them.
#pragma once
#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include "pcflow/geometry/io/point_table.hpp"
#include "pcflow/geometry/types.hpp"

namespace pcflow {

struct TriangleMesh {
  std::vector<Vec3> vertices;
  std::vector<std::array<Index, 3>> triangles;  // polygons are fanned into triangles
  std::vector<ColumnData> vertexColumns;        // one row per vertex, named as readPoints names them
  std::vector<std::string> warnings;            // faces dropped as non-manifold, ...
};

// Polygons fanned into triangles; triangles with a repeated corner are
// dropped with a warning. FormatError when the file cannot be read or has no
// faces.
TriangleMesh readMesh(const std::filesystem::path& file);

// The same for a table already read (its faces may be empty: no triangles).
TriangleMesh triangulate(PointTable table);

}  // namespace pcflow
