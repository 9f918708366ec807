#include "pcflow/nodes/origin_column.hpp"

#include <cstdint>
#include <numeric>
#include <vector>

namespace pcflow::nodes {

static bool hasOrigin(const PointCloud& cloud) {
  const Column* origin = cloud.find("origin");
  return origin && origin->width() == 1;
}

PointCloud withOrigin(PointCloud moved, const PointCloud& input) {
  if (hasOrigin(input)) return moved;
  std::vector<std::int32_t> rows(input.size());
  std::iota(rows.begin(), rows.end(), 0);
  return moved.with(Column::typed("origin", 1, std::move(rows)));
}

PointCloud withOrigin(PointCloud selected, const PointCloud& input, std::span<const Index> rows) {
  if (hasOrigin(input)) return selected;
  return selected.with(Column::typed("origin", 1, std::vector<std::int32_t>(rows.begin(), rows.end())));
}

}  // namespace pcflow::nodes
