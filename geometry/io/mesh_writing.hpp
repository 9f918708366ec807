// Writing a triangle mesh (PLY binary or ascii, OFF, OBJ, STL) through
// OpenMesh's writers, atomically (temp file + rename, as writePoints).
#pragma once
#include <array>
#include <filesystem>
#include <span>
#include <vector>

#include "pcflow/geometry/io/atomic_file.hpp"
#include "pcflow/geometry/io/point_table.hpp"
#include "pcflow/geometry/types.hpp"

namespace pcflow {

enum class MeshFormat { ply, ply_ascii, off, obj, stl };

// What writeMesh reads, borrowed: vertices, triangles (vertex indices) and
// vertex columns. Only `normal` (width 3) and `color` (width 3, 0..255) are
// written; the other columns are not.
struct TriangleMeshView {
  Positions vertices;
  std::span<const std::array<Index, 3>> triangles;
  std::vector<ColumnView> vertexColumns;
};

// What each format keeps besides positions and triangles: PLY normals and
// colours; OFF normals and colours (NOFF, COFF, CNOFF); OBJ normals; STL
// neither (float positions, facet normals computed from the triangles).
// Positions are doubles in PLY, 17 significant digits in OFF and OBJ
// (both read back exactly), floats in STL. The STL is binary.
// FormatError "cannot write 'FILE': ..." when the folder is missing or not
// writable, a triangle names a missing vertex or would make the mesh
// non-manifold, or OpenMesh's writer fails; the final name then keeps
// whatever it held before.
CommittedFile writeMesh(const TriangleMeshView& mesh, const std::filesystem::path& file,
                        MeshFormat format = MeshFormat::ply);

// The columns `format` keeps of those named: a subset of {"normal", "color"}.
std::vector<std::string> meshColumnsKept(MeshFormat format);

}  // namespace pcflow
