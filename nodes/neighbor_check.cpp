#include "pcflow/nodes/neighbor_check.hpp"

#include <stdexcept>
#include <string>

namespace pcflow::nodes {

const Neighbors& neighborsOf(const NodeContext& context, const PointCloud& cloud, std::string_view port) {
  const Neighbors& neighbors = context.in<Neighbors>(port);
  const std::string mismatch =
      "the neighbor lists were built on other points than this node's `points` input (wire the same cloud into both)";
  if (neighbors.size() != cloud.size())
    throw std::runtime_error(mismatch + ": they are for " + std::to_string(neighbors.size()) + " points, the cloud has " +
                             std::to_string(cloud.size()));
  if (neighbors.positions == Digest{})
    throw std::runtime_error("the neighbor lists in `" + std::string(port) +
                             "` do not say which points they were built on (a host building them sets "
                             "Neighbors::positions to its cloud's positionsDigest())");
  if (neighbors.positions != cloud.positionsDigest()) throw std::runtime_error(mismatch);
  return neighbors;
}

}  // namespace pcflow::nodes
