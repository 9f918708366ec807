// Exact distance from points to a triangle mesh: the truth for a scan whose
// surface is a mesh (fandisk.off), as CGAL's AABB_tree::closest_point and
// Open3D's RaycastingScene::compute_distance give it.
//
//   const TriangleMeshDistance mesh(vertices, triangles);
//   const double d = mesh.closest(p).distance;
//
// The triangles in an AabbTree (aabb_tree.hpp), each by Ericson's region
// test ("Real-Time Collision Detection", 2005, §5.1.5). Unsigned: a mesh
// need not be closed or consistently oriented.
#pragma once
#include <array>
#include <vector>

#include "pcflow/geometry/meshing/aabb_tree.hpp"
#include "pcflow/geometry/progress.hpp"
#include "pcflow/geometry/types.hpp"

namespace pcflow {

// The point of segment [a, b] nearest to p (a when a = b).
Vec3 closestPointOnSegment(const Vec3& p, const Vec3& a, const Vec3& b);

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
  Vec3 closestOn(Index triangle, const Vec3& p) const;
  std::vector<Vec3> vertices_;
  std::vector<std::array<Index, 3>> corners_;
  AabbTree tree_;  // over corners_
};

}  // namespace pcflow
