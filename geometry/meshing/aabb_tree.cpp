#include "pcflow/geometry/meshing/aabb_tree.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace pcflow {
namespace {

constexpr Index kLeafSize = 4;

}  // namespace

AabbTree::AabbTree(std::span<const Bounds> bounds) {
  if (bounds.size() >= std::numeric_limits<Index>::max() / 2)
    throw std::invalid_argument("AabbTree: too many primitives (" + std::to_string(bounds.size()) + ")");
  if (bounds.empty()) return;
  order_.resize(bounds.size());
  for (std::size_t i = 0; i < order_.size(); ++i) order_[i] = static_cast<Index>(i);
  nodes_.reserve(2 * bounds.size() / kLeafSize + 2);
  nodes_.emplace_back();
  build(bounds, 0, 0, static_cast<Index>(order_.size()));
}

// Fills node `self` for the primitives order_[begin, end): its box, and
// either the leaf's range or a pair of children built the same way.
void AabbTree::build(std::span<const Bounds> bounds, Index self, Index begin, Index end) {
  Vec3 lower = Vec3::Constant(std::numeric_limits<double>::infinity()), upper = -lower;
  Vec3 centroidLower = lower, centroidUpper = upper;
  for (Index i = begin; i < end; ++i) {
    const Bounds& primitive = bounds[order_[i]];
    lower = lower.cwiseMin(primitive.lower);
    upper = upper.cwiseMax(primitive.upper);
    centroidLower = centroidLower.cwiseMin(primitive.centroid);
    centroidUpper = centroidUpper.cwiseMax(primitive.centroid);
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
  // Ties by primitive index, so the split is one function of the input.
  const auto at = [&](Index i) { return order_.begin() + static_cast<std::ptrdiff_t>(i); };
  std::nth_element(at(begin), at(middle), at(end), [&](Index s, Index t) {
    const double cs = bounds[s].centroid[axis], ct = bounds[t].centroid[axis];
    return cs < ct || (cs == ct && s < t);
  });
  const auto left = static_cast<Index>(nodes_.size());
  nodes_.emplace_back();
  nodes_.emplace_back();
  nodes_[self].first = left;
  nodes_[self].count = 0;
  build(bounds, left, begin, middle);
  build(bounds, left + 1, middle, end);
}

}  // namespace pcflow
