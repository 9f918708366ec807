// Exact distance from points to a triangle mesh: the truth for a scan whose
// surface is a mesh (fandisk.off), as CGAL's AABB_tree::closest_point and
// Open3D's RaycastingScene::compute_distance give it.
//
//   const TriangleMeshDistance mesh(vertices, triangles);
//   const double d = mesh.closest(p).distance;
//
// A bounding-volume hierarchy of axis-aligned boxes over the triangles
// (median split of the centroids along the longest axis, 4 triangles a
// leaf), searched nearest box first and pruned by the best distance so far;
// each triangle by Ericson's region test ("Real-Time Collision Detection",
// 2005, §5.1.5). Unsigned: a mesh need not be closed or consistently
// oriented.
#pragma once
#include <array>
#include <vector>

#include "pcflow/geometry/progress.hpp"
#include "pcflow/geometry/types.hpp"

namespace pcflow {

// The point of triangle (a, b, c) nearest to p. A degenerate triangle (zero
// area) is the union of its edges, and of its one point when all three
// coincide.
Vec3 closestPointOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c);

class TriangleMeshDistance {
 public:
  // std::invalid_argument for no triangles, a corner index out of range, or
  // a vertex that is not finite. Copies the arrays it needs.
  TriangleMeshDistance(std::vector<Vec3> vertices, const std::vector<std::array<Index, 3>>& triangles);

  struct Nearest {
    double distance = 0;
    Vec3 point = Vec3::Zero();  // the closest point of the mesh
    Index triangle = 0;         // the triangle it lies on (the lowest index on a tie)
  };
  // The closest point of the mesh to p; a non-finite p gives NaN.
  Nearest closest(const Vec3& p) const;

  // closest(p).distance of every point, in parallel; progress counts points.
  std::vector<double> distances(Positions points, const ProgressFn& progress = {}) const;

  std::size_t triangleCount() const { return corners_.size(); }

 private:
  struct Node {
    Vec3 lower, upper;  // the box of the node's triangles
    Index first = 0;    // leaf: first of `count` triangles in order_; inner: the left child (the right is first + 1)
    Index count = 0;    // 0 for an inner node
  };
  void build(Index self, Index begin, Index end);
  std::vector<Vec3> vertices_;
  std::vector<std::array<Index, 3>> corners_;
  std::vector<Index> order_;  // triangle indices, leaves' ranges
  std::vector<Node> nodes_;   // nodes_[0] is the root
};

}  // namespace pcflow
