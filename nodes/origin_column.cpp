#include "pcflow/nodes/origin_column.hpp"

#include <cstdint>
#include <numeric>
#include <vector>

namespace pcflow::nodes {

PointCloud withOrigin(PointCloud moved, const PointCloud& input) {
  const Column* origin = input.find("origin");
  if (origin && origin->width() == 1) return moved;
  std::vector<std::int32_t> rows(input.size());
  std::iota(rows.begin(), rows.end(), 0);
  return moved.with(Column::typed("origin", 1, std::move(rows)));
}

}  // namespace pcflow::nodes
