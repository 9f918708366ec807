// A bounding-volume hierarchy of axis-aligned boxes over primitives
// (triangles, segments) for nearest-primitive queries: what
// TriangleMeshDistance searches the triangles with, and mesh sampling the
// sharp edges; and for the primitives near a box: what checkMesh finds the
// candidate pairs of self-intersecting triangles with.
//
//   const AabbTree tree(bounds);  // one {lower, upper, centroid} per primitive
//   const auto nearest = tree.nearest(p, [&](Index i) { return squaredDistanceTo(i, p); });
//   tree.forEachOverlapCandidate(lower, upper, [&](Index i) { ... });
//
// Built by median split of the centroids along their longest axis, 4
// primitives a leaf; searched nearest box first and pruned by the best
// distance so far. The answer is the exact minimum of the caller's distance
// (the boxes only prune), with the lowest index on a tie, so it does not
// depend on the tree's shape.
#pragma once
#include <cmath>
#include <limits>
#include <span>
#include <vector>

#include "pcflow/geometry/types.hpp"

namespace pcflow {

class AabbTree {
 public:
  struct Bounds {
    Vec3 lower, upper;  // a box holding the primitive
    Vec3 centroid;      // where the primitive is for the split (inside the box)
  };
  // Primitive i is bounds[i]; std::invalid_argument for more than the index
  // type holds. No primitives: every query answers infinity.
  explicit AabbTree(std::span<const Bounds> bounds);

  struct Nearest {
    double squaredDistance = std::numeric_limits<double>::infinity();
    Index primitive = 0;  // meaningless when squaredDistance is infinite
  };
  // The primitive i of least squaredDistance(i), the squared distance from p
  // to primitive i (the caller's exact one; the tree uses p only to order and
  // prune the boxes). p must be finite.
  template <class SquaredDistance>
  Nearest nearest(const Vec3& p, SquaredDistance&& squaredDistance) const;

  // visit(i) once for each primitive i of every leaf whose box meets the
  // closed box [lower, upper]: every primitive whose box meets it, and some
  // whose box does not (the tree keeps the leaves' boxes only; the caller
  // tests its own). In no particular order.
  template <class Visit>
  void forEachOverlapCandidate(const Vec3& lower, const Vec3& upper, Visit&& visit) const;

  std::size_t size() const { return order_.size(); }

 private:
  struct Node {
    Vec3 lower, upper;  // the box of the node's primitives
    Index first = 0;    // leaf: first of `count` primitives in order_; inner: the left child (the right is first + 1)
    Index count = 0;    // 0 for an inner node
  };
  void build(std::span<const Bounds> bounds, Index self, Index begin, Index end);
  static double boxSquaredDistance(const Vec3& p, const Node& node) {
    return (node.lower - p).cwiseMax(p - node.upper).cwiseMax(0.0).squaredNorm();
  }
  std::vector<Index> order_;  // primitive indices, leaves' ranges
  std::vector<Node> nodes_;   // nodes_[0] is the root; empty without primitives
};

template <class SquaredDistance>
AabbTree::Nearest AabbTree::nearest(const Vec3& p, SquaredDistance&& squaredDistance) const {
  Nearest best;
  if (nodes_.empty()) return best;
  Index stack[128];  // depth <= log2(primitives) + 1 with median splits, two entries a level
  int depth = 0;
  stack[depth++] = 0;
  while (depth > 0) {
    const Node& node = nodes_[stack[--depth]];
    if (boxSquaredDistance(p, node) > best.squaredDistance) continue;
    if (node.count > 0) {
      for (Index i = node.first; i < node.first + node.count; ++i) {
        const Index primitive = order_[i];
        const double squared = squaredDistance(primitive);
        if (squared < best.squaredDistance || (squared == best.squaredDistance && primitive < best.primitive)) {
          best.squaredDistance = squared;
          best.primitive = primitive;
        }
      }
      continue;
    }
    // The nearer child is searched first: pushed last.
    const Index left = node.first, right = node.first + 1;
    if (boxSquaredDistance(p, nodes_[left]) <= boxSquaredDistance(p, nodes_[right])) {
      stack[depth++] = right;
      stack[depth++] = left;
    } else {
      stack[depth++] = left;
      stack[depth++] = right;
    }
  }
  return best;
}

template <class Visit>
void AabbTree::forEachOverlapCandidate(const Vec3& lower, const Vec3& upper, Visit&& visit) const {
  if (nodes_.empty()) return;
  Index stack[128];  // as in nearest()
  int depth = 0;
  stack[depth++] = 0;
  while (depth > 0) {
    const Node& node = nodes_[stack[--depth]];
    if ((node.lower.array() > upper.array()).any() || (lower.array() > node.upper.array()).any()) continue;
    if (node.count > 0) {
      for (Index i = node.first; i < node.first + node.count; ++i) visit(order_[i]);
      continue;
    }
    stack[depth++] = node.first;
    stack[depth++] = node.first + 1;
  }
}

}  // namespace pcflow
