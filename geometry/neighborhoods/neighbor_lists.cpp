#include "pcflow/geometry/neighborhoods/neighbor_lists.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace pcflow {

void checkNeighborLists(std::string_view who, const NeighborLists& lists, std::size_t points) {
  const std::string prefix = std::string(who) + ": ";
  if (lists.size() != points)
    throw std::invalid_argument(prefix + "the neighbor lists are for " + std::to_string(lists.size()) +
                                " points, the cloud has " + std::to_string(points));
  if (points == 0) return;
  if (lists.offsets.front() != 0 || lists.offsets.back() != lists.indices.size() ||
      !std::is_sorted(lists.offsets.begin(), lists.offsets.end()))
    throw std::invalid_argument(prefix + "malformed neighbor lists (offsets)");
  const auto bad = std::find_if(lists.indices.begin(), lists.indices.end(), [points](Index j) { return j >= points; });
  if (bad != lists.indices.end())
    throw std::invalid_argument(prefix + "neighbor index " + std::to_string(*bad) + " is out of range for a cloud of " +
                                std::to_string(points) + " points");
}

void checkFinitePoints(std::string_view who, Positions points, std::size_t minPoints) {
  const std::string prefix = std::string(who) + ": ";
  if (points.size() < minPoints)
    throw std::invalid_argument(prefix + "a cloud of " + std::to_string(points.size()) + " points has too few: at least " +
                                std::to_string(minPoints) + " are needed");
  for (std::size_t i = 0; i < points.size(); ++i)
    if (!points[i].allFinite())
      throw std::invalid_argument(prefix + "point " + std::to_string(i) +
                                  " has a non-finite coordinate; remove such points first");
}

}  // namespace pcflow
