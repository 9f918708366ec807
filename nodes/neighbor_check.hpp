// The neighbor lists a node is given must be those of its own points: lists
// built on another cloud index the wrong points and give plausible garbage
// (a KNN of a sphere over a torus of the same size: 52° of normal error).
#pragma once
#include <string_view>

#include "pcflow/graph/neighbors.hpp"
#include "pcflow/graph/node_context.hpp"
#include "pcflow/graph/point_cloud.hpp"

namespace pcflow::nodes {

// The Neighbors wired into input `port`, once checked to have been built on
// `cloud`'s very positions (Neighbors::positions against
// PointCloud::positionsDigest()); std::runtime_error otherwise.
const Neighbors& neighborsOf(const NodeContext& context, const PointCloud& cloud,
                             std::string_view port = "neighbors");

}  // namespace pcflow::nodes
