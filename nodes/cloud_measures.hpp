// A cloud's mean spacing and bounding-box diagonal, the units of `N spacing`
// and `N diagonal` lengths, computed once per set of positions: memoised by
// the positions' digest, so the nodes of a pipeline (and AddNoise's two
// lengths) that measure the same cloud pay for one spacing estimate.
//
// The cloud's k-d tree is shared by the nodes that search the cloud at the
// same time (KNN, RadiusGraph, CurvatureEstimator's balls, which the
// scheduler runs side by side), through the positions buffer
// (PointCloud::derivedFromPositions), and not kept once they are done:
// keeping it cost a measured 36 MiB of the 1M demo's 264 MiB peak (its
// leaf-ordered copy of the points and its index are 28 bytes a point, the
// nodes the rest), to save a 0.4 s build that
// no shipped pipeline repeats.
#pragma once
#include <memory>

#include "pcflow/geometry/neighborhoods/kd_tree.hpp"
#include "pcflow/graph/point_cloud.hpp"

namespace pcflow::nodes {

double cloudSpacing(const PointCloud& cloud);   // estimateSpacing (geometry/neighborhoods/spacing.hpp)
double cloudDiagonal(const PointCloud& cloud);  // boundingBoxDiagonal (geometry/bounding_box.hpp)
// How many measures were computed rather than remembered, since the process
// started: what the tests of the memo count.
std::size_t cloudMeasuresComputed();
// The tree over the cloud's positions, the one in use if another node holds
// it; `progress` reports its build when this call is the one that builds it.
std::shared_ptr<const KdTree> cloudTree(const PointCloud& cloud, const ProgressFn& progress = {});
std::size_t cloudTreesBuilt();  // since the process started, for the tests

}  // namespace pcflow::nodes
