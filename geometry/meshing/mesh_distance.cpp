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

constexpr Index kLeafSize = 4;

Vec3 closestPointOnSegment(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a;
  const double length2 = ab.squaredNorm();
  if (!(length2 > 0)) return a;
  return a + std::clamp((p - a).dot(ab) / length2, 0.0, 1.0) * ab;
}

// Squared distance from p to the box [lower, upper] (0 inside).
double boxSquaredDistance(const Vec3& p, const Vec3& lower, const Vec3& upper) {
  return (lower - p).cwiseMax(p - upper).cwiseMax(0.0).squaredNorm();
}

}  // namespace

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
    : vertices_(std::move(vertices)), corners_(triangles) {
  if (corners_.empty()) throw std::invalid_argument("TriangleMeshDistance: the mesh has no triangles");
  if (corners_.size() >= std::numeric_limits<Index>::max() / 2)
    throw std::invalid_argument("TriangleMeshDistance: too many triangles");
  for (std::size_t v = 0; v < vertices_.size(); ++v)
    if (!vertices_[v].allFinite())
      throw std::invalid_argument("TriangleMeshDistance: vertex " + std::to_string(v) + " is not finite");
  for (std::size_t t = 0; t < corners_.size(); ++t)
    for (const Index corner : corners_[t])
      if (corner >= vertices_.size())
        throw std::invalid_argument("TriangleMeshDistance: triangle " + std::to_string(t) + " has corner " +
                                    std::to_string(corner) + ", but the mesh has " +
                                    std::to_string(vertices_.size()) + " vertices");
  order_.resize(corners_.size());
  for (std::size_t t = 0; t < order_.size(); ++t) order_[t] = static_cast<Index>(t);
  nodes_.reserve(2 * corners_.size() / kLeafSize + 2);
  nodes_.emplace_back();
  build(0, 0, static_cast<Index>(order_.size()));
}

// Fills node `self` for the triangles order_[begin, end): its box, and
// either the leaf's range or a pair of children built the same way.
void TriangleMeshDistance::build(Index self, Index begin, Index end) {
  const auto centroid = [&](Index t) {
    const auto& c = corners_[t];
    return Vec3((vertices_[c[0]] + vertices_[c[1]] + vertices_[c[2]]) / 3);
  };
  Vec3 lower = Vec3::Constant(std::numeric_limits<double>::infinity()), upper = -lower;
  Vec3 centroidLower = lower, centroidUpper = upper;
  for (Index i = begin; i < end; ++i) {
    for (const Index corner : corners_[order_[i]]) {
      lower = lower.cwiseMin(vertices_[corner]);
      upper = upper.cwiseMax(vertices_[corner]);
    }
    const Vec3 middle = centroid(order_[i]);
    centroidLower = centroidLower.cwiseMin(middle);
    centroidUpper = centroidUpper.cwiseMax(middle);
  }
  nodes_[self].lower = lower;
  nodes_[self].upper = upper;
  if (end - begin <= kLeafSize) {
    nodes_[self].first = begin;
    nodes_[self].count = end - begin;
    return;
  }
  int axis = 0;
  const Vec3 extent = centroidUpper - centroidLower;
  for (int k = 1; k < 3; ++k)
    if (extent[k] > extent[axis]) axis = k;
  const Index middle = begin + (end - begin) / 2;
  // Ties by triangle index, so the split (and every answer) is one function of the input.
  const auto at = [&](Index i) { return order_.begin() + static_cast<std::ptrdiff_t>(i); };
  std::nth_element(at(begin), at(middle), at(end), [&](Index s, Index t) {
    const double cs = centroid(s)[axis], ct = centroid(t)[axis];
    return cs < ct || (cs == ct && s < t);
  });
  const auto left = static_cast<Index>(nodes_.size());
  nodes_.emplace_back();
  nodes_.emplace_back();
  nodes_[self].first = left;
  nodes_[self].count = 0;
  build(left, begin, middle);
  build(left + 1, middle, end);
}

TriangleMeshDistance::Nearest TriangleMeshDistance::closest(const Vec3& p) const {
  Nearest best;
  if (!p.allFinite()) {
    best.distance = std::numeric_limits<double>::quiet_NaN();
    best.point = Vec3::Constant(best.distance);
    return best;
  }
  double bestSquared = std::numeric_limits<double>::infinity();
  Index stack[128];  // depth <= log2(triangles) + 1 with median splits, two entries a level
  int depth = 0;
  stack[depth++] = 0;
  while (depth > 0) {
    const Node& node = nodes_[stack[--depth]];
    if (boxSquaredDistance(p, node.lower, node.upper) > bestSquared) continue;
    if (node.count > 0) {
      for (Index i = node.first; i < node.first + node.count; ++i) {
        const Index t = order_[i];
        const auto& c = corners_[t];
        const Vec3 point = closestPointOnTriangle(p, vertices_[c[0]], vertices_[c[1]], vertices_[c[2]]);
        const double squared = (point - p).squaredNorm();
        if (squared < bestSquared || (squared == bestSquared && t < best.triangle)) {
          bestSquared = squared;
          best.point = point;
          best.triangle = t;
        }
      }
      continue;
    }
    // The nearer child is searched first: pushed last.
    const Index left = node.first, right = node.first + 1;
    const double leftDistance = boxSquaredDistance(p, nodes_[left].lower, nodes_[left].upper);
    const double rightDistance = boxSquaredDistance(p, nodes_[right].lower, nodes_[right].upper);
    if (leftDistance <= rightDistance) {
      stack[depth++] = right;
      stack[depth++] = left;
    } else {
      stack[depth++] = left;
      stack[depth++] = right;
    }
  }
  best.distance = std::sqrt(bestSquared);
  return best;
}

std::vector<double> TriangleMeshDistance::distances(Positions points, const ProgressFn& progress) const {
  std::vector<double> result(points.size());
  parallelFor(points.size(), [&](std::size_t i) { result[i] = closest(points[i]).distance; }, progress);
  return result;
}

}  // namespace pcflow
