// A cloud's mean spacing and bounding-box diagonal, the units of `N spacing`
// and `N diagonal` lengths, computed once per set of positions: memoised by
// the positions' digest, so the nodes of a pipeline (and AddNoise's two
// lengths) that measure the same cloud pay for one spacing estimate.
#pragma once
#include "pcflow/graph/point_cloud.hpp"

namespace pcflow::nodes {

double cloudSpacing(const PointCloud& cloud);   // estimateSpacing (geometry/neighborhoods/spacing.hpp)
double cloudDiagonal(const PointCloud& cloud);  // boundingBoxDiagonal (geometry/bounding_box.hpp)
// How many measures were computed rather than remembered, since the process
// started: what the tests of the memo count.
std::size_t cloudMeasuresComputed();

}  // namespace pcflow::nodes
