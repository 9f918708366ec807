// Between the readers' PointTable (geometry/io) and the graph's PointCloud:
// buffers are moved in, and writers read a cloud through a view, uncopied.
#pragma once
#include "pcflow/geometry/io/point_table.hpp"
#include "pcflow/graph/point_cloud.hpp"

namespace pcflow::nodes {

PointCloud toPointCloud(PointTable table);
// Borrows the cloud's buffers: valid while `cloud` lives.
PointsView toPointsView(const PointCloud& cloud);

}  // namespace pcflow::nodes
