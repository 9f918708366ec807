// Writing a triangle mesh (PLY binary or ascii, OFF, OBJ, STL) atomically
// (temp file + rename, as writePoints). PLY goes through writePly with a
// face element, OFF and OBJ are written here (17 significant digits), STL
// through OpenMesh's binary writer (the format holds floats).
#pragma once
#include <array>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "pcflow/geometry/io/atomic_file.hpp"
#include "pcflow/geometry/io/point_table.hpp"
#include "pcflow/geometry/types.hpp"

namespace pcflow {

enum class MeshFormat { ply, ply_ascii, off, obj, stl };

// What writeMesh reads, borrowed: vertices, triangles (vertex indices) and
// vertex columns.
struct TriangleMeshView {
  Positions vertices;
  std::span<const std::array<Index, 3>> triangles;
  std::vector<ColumnView> vertexColumns;
};

// What each format keeps besides positions and triangles: PLY every vertex
// column in its own type (readMesh gives them back), OBJ `normal` (as vn),
// OFF and STL none. Positions read back as the same doubles from PLY, OFF
// and OBJ; STL holds floats (binary, facet normals from the triangles).
// FormatError "cannot write 'FILE': ..." when the folder is missing or not
// writable, a triangle names a missing vertex, a column has the wrong row
// count, or (STL) a triangle would make the mesh non-manifold; the final
// name then keeps whatever it held before.
CommittedFile writeMesh(const TriangleMeshView& mesh, const std::filesystem::path& file,
                        MeshFormat format = MeshFormat::ply);

// Whether `format` keeps the vertex column `column` of `width` components.
bool meshFormatKeeps(MeshFormat format, const std::string& column, int width);

}  // namespace pcflow
