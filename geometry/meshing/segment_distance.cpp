#include "pcflow/geometry/meshing/segment_distance.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "pcflow/geometry/meshing/mesh_distance.hpp"

namespace pcflow {
namespace {

// The boxes of the segments, once their endpoints are checked (the constructor's errors).
std::vector<AabbTree::Bounds> checkedSegmentBounds(const std::vector<Vec3>& vertices,
                                                   const std::vector<std::array<Index, 2>>& segments) {
  std::vector<AabbTree::Bounds> bounds(segments.size());
  for (std::size_t s = 0; s < segments.size(); ++s) {
    for (const Index end : segments[s]) {
      if (end >= vertices.size())
        throw std::invalid_argument("SegmentSetDistance: segment " + std::to_string(s) + " ends at vertex " +
                                    std::to_string(end) + ", but there are " + std::to_string(vertices.size()) +
                                    " vertices");
      if (!vertices[end].allFinite())
        throw std::invalid_argument("SegmentSetDistance: vertex " + std::to_string(end) + " is not finite");
    }
    const Vec3 &a = vertices[segments[s][0]], &b = vertices[segments[s][1]];
    bounds[s] = {a.cwiseMin(b), a.cwiseMax(b), (a + b) / 2};
  }
  return bounds;
}

}  // namespace

SegmentSetDistance::SegmentSetDistance(std::vector<Vec3> vertices, std::vector<std::array<Index, 2>> segments)
    : vertices_(std::move(vertices)), segments_(std::move(segments)), tree_(checkedSegmentBounds(vertices_, segments_)) {}

double SegmentSetDistance::distance(const Vec3& p) const {
  if (!p.allFinite()) return std::numeric_limits<double>::quiet_NaN();
  return std::sqrt(tree_
                       .nearest(p,
                                [&](Index s) {
                                  const Vec3& a = vertices_[segments_[s][0]];
                                  return (closestPointOnSegment(p, a, vertices_[segments_[s][1]]) - p).squaredNorm();
                                })
                       .squaredDistance);
}

}  // namespace pcflow
