// Between the readers' and writers' PointTable (geometry/io) and the graph's
// PointCloud: buffers are moved in, copied out.
#pragma once
#include "pcflow/geometry/io/point_table.hpp"
#include "pcflow/graph/point_cloud.hpp"

namespace pcflow::nodes {

PointCloud toPointCloud(PointTable table);
PointTable toPointTable(const PointCloud& cloud);

}  // namespace pcflow::nodes
