// Exact distance from points to the nearest of a set of line segments: the
// distance to a mesh's sharp edges (mesh_sampling.hpp's truth.edge_distance).
//
//   const SegmentSetDistance edges(vertices, {{0, 1}, {1, 2}});
//   const double d = edges.distance(p);
//
// The segments in an AabbTree (aabb_tree.hpp), each by the clamped
// projection onto its line (closestPointOnSegment).
#pragma once
#include <array>
#include <vector>

#include "pcflow/geometry/meshing/aabb_tree.hpp"
#include "pcflow/geometry/types.hpp"

namespace pcflow {

class SegmentSetDistance {
 public:
  // Segment s runs from vertices[segments[s][0]] to vertices[segments[s][1]].
  // std::invalid_argument for an index out of range or an endpoint that is
  // not finite. No segments is allowed: every distance is then infinity.
  SegmentSetDistance(std::vector<Vec3> vertices, std::vector<std::array<Index, 2>> segments);

  // The distance from p to the nearest segment; infinity without segments,
  // NaN for a p that is not finite.
  double distance(const Vec3& p) const;

  std::size_t segmentCount() const { return segments_.size(); }

 private:
  std::vector<Vec3> vertices_;
  std::vector<std::array<Index, 2>> segments_;
  AabbTree tree_;  // over segments_
};

}  // namespace pcflow
