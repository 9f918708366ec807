// What point-file readers produce and writers consume: positions plus named
// per-point columns, in plain vectors (no graph types).
#pragma once
#include <array>
#include <span>
#include <string>
#include <vector>

#include "pcflow/geometry/column_values.hpp"
#include "pcflow/geometry/types.hpp"

namespace pcflow {

// One per-point attribute: `width` values per point, point-major
// (values[i * width + c]), in the type the file stores them in where that is
// lossless (docs/formats.md).
struct ColumnData {
  std::string name;
  int width = 1;
  ColumnValues values;

  ColumnType type() const { return values.type(); }
  ColumnView view() const { return {name, width, values.type(), values.data(), width ? values.size() / static_cast<std::size_t>(width) : 0}; }
};

// What writers read: positions and columns, borrowed, so that writing a
// PointCloud copies nothing.
struct PointsView {
  Positions positions;
  std::vector<ColumnView> columns;
  // A mesh's triangles (indices into positions); writePly adds them as a
  // face element when there are any.
  std::span<const std::array<Index, 3>> triangles = {};
};

struct PointTable {
  std::vector<Vec3> positions;
  std::vector<ColumnData> columns;
  std::vector<std::string> warnings;  // things skipped or repaired while reading
  // The file's polygons, when it has faces (a PLY `face` element, OFF faces,
  // OBJ `f` lines): polygon f is faceIndices[faceOffsets[f] .. faceOffsets[f + 1]),
  // 0-based point indices. Both empty for a plain cloud.
  std::vector<std::size_t> faceOffsets;
  std::vector<Index> faceIndices;

  std::size_t faceCount() const { return faceOffsets.empty() ? 0 : faceOffsets.size() - 1; }
  void addFace(const std::vector<Index>& corners) {
    if (faceOffsets.empty()) faceOffsets.push_back(0);
    faceIndices.insert(faceIndices.end(), corners.begin(), corners.end());
    faceOffsets.push_back(faceIndices.size());
  }

  PointsView view() const {
    PointsView result{positions, {}};
    for (const auto& column : columns) result.columns.push_back(column.view());
    return result;
  }

  const ColumnData* find(const std::string& name) const {
    for (const auto& column : columns)
      if (column.name == name) return &column;
    return nullptr;
  }
};

}  // namespace pcflow
