#include "pcflow/geometry/meshing/mesh_distance.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "pcflow/geometry/parallel.hpp"

namespace pcflow {
namespace {

// The boxes of the triangles, once the mesh is checked (the constructor's errors).
std::vector<AabbTree::Bounds> checkedTriangleBounds(const std::vector<Vec3>& vertices,
                                                    const std::vector<std::array<Index, 3>>& triangles) {
  if (triangles.empty()) throw std::invalid_argument("TriangleMeshDistance: the mesh has no triangles");
  if (triangles.size() >= std::numeric_limits<Index>::max() / 2)
    throw std::invalid_argument("TriangleMeshDistance: too many triangles");
  for (std::size_t v = 0; v < vertices.size(); ++v)
    if (!vertices[v].allFinite())
      throw std::invalid_argument("TriangleMeshDistance: vertex " + std::to_string(v) + " is not finite");
  std::vector<AabbTree::Bounds> bounds(triangles.size());
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    for (const Index corner : triangles[t])
      if (corner >= vertices.size())
        throw std::invalid_argument("TriangleMeshDistance: triangle " + std::to_string(t) + " has corner " +
                                    std::to_string(corner) + ", but the mesh has " +
                                    std::to_string(vertices.size()) + " vertices");
    const Vec3 &a = vertices[triangles[t][0]], &b = vertices[triangles[t][1]], &c = vertices[triangles[t][2]];
    bounds[t] = {a.cwiseMin(b).cwiseMin(c), a.cwiseMax(b).cwiseMax(c), (a + b + c) / 3};
  }
  return bounds;
}

}  // namespace

Vec3 closestPointOnSegment(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a;
  const double length2 = ab.squaredNorm();
  if (!(length2 > 0)) return a;
  return a + std::clamp((p - a).dot(ab) / length2, 0.0, 1.0) * ab;
}

Vec3 closestPointOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = b - a, ac = c - a;
  if (!(ab.cross(ac).squaredNorm() > 0)) {
    // Degenerate: the nearest of the three edges.
    Vec3 best = closestPointOnSegment(p, a, b);
    for (const Vec3& candidate : {closestPointOnSegment(p, b, c), closestPointOnSegment(p, c, a)})
      if ((candidate - p).squaredNorm() < (best - p).squaredNorm()) best = candidate;
    return best;
  }
  // Ericson 2005, §5.1.5: find the Voronoi region of p (vertex, edge or
  // face) from the signs of the dot products, then project onto it.
  const Vec3 ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + d1 / (d1 - d3) * ab;
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + d2 / (d2 - d6) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0) return b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b);
  const double denominator = 1 / (va + vb + vc);
  return a + ab * (vb * denominator) + ac * (vc * denominator);
}

TriangleMeshDistance::TriangleMeshDistance(std::vector<Vec3> vertices,
                                           const std::vector<std::array<Index, 3>>& triangles)
    : vertices_(std::move(vertices)), corners_(triangles), tree_(checkedTriangleBounds(vertices_, corners_)) {}

Vec3 TriangleMeshDistance::closestOn(Index triangle, const Vec3& p) const {
  const auto& c = corners_[triangle];
  return closestPointOnTriangle(p, vertices_[c[0]], vertices_[c[1]], vertices_[c[2]]);
}

TriangleMeshDistance::Nearest TriangleMeshDistance::closest(const Vec3& p) const {
  Nearest best;
  if (!p.allFinite()) {
    best.distance = std::numeric_limits<double>::quiet_NaN();
    best.point = Vec3::Constant(best.distance);
    return best;
  }
  const AabbTree::Nearest nearest =
      tree_.nearest(p, [&](Index triangle) { return (closestOn(triangle, p) - p).squaredNorm(); });
  best.distance = std::sqrt(nearest.squaredDistance);
  best.point = closestOn(nearest.primitive, p);
  best.triangle = nearest.primitive;
  return best;
}

std::vector<double> TriangleMeshDistance::distances(Positions points, const ProgressFn& progress) const {
  std::vector<double> result(points.size());
  parallelFor(points.size(), [&](std::size_t i) { result[i] = closest(points[i]).distance; }, progress);
  return result;
}

}  // namespace pcflow
