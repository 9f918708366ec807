// The `origin` column of a node that moves points (the denoisers): each
// output row names the raw point it came from.
#pragma once
#include "pcflow/graph/point_cloud.hpp"

namespace pcflow::nodes {

// `moved` (rows in the input's order) with the input's own `origin` when it
// has one of one index a row (it names the raw cloud), else each row's index.
PointCloud withOrigin(PointCloud moved, const PointCloud& input);

}  // namespace pcflow::nodes
