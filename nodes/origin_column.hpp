// The `origin` column of a node that moves points (the denoisers, MCMStep):
// each output row names the raw point it came from.
#pragma once
#include <span>

#include "pcflow/graph/point_cloud.hpp"

namespace pcflow::nodes {

// `moved` (rows in the input's order) with the input's own `origin` when it
// has one of one index a row (it names the raw cloud), else each row's index.
PointCloud withOrigin(PointCloud moved, const PointCloud& input);
// The same for `selected`, whose row i is the input's row rows[i]
// (PointCloud::selectRows keeps the input's own `origin`).
PointCloud withOrigin(PointCloud selected, const PointCloud& input, std::span<const Index> rows);

}  // namespace pcflow::nodes
