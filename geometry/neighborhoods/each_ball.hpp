// Visiting every point's radius ball without keeping neighbor lists: each
// ball is searched, handed to the caller and dropped (at 30 neighbors the
// lists would be 120 bytes a point). Included by .cpp files only (it pulls in
// TBB through parallel.hpp).
#pragma once
#include <span>
#include <vector>

#include "pcflow/geometry/neighborhoods/kd_tree.hpp"
#include "pcflow/geometry/parallel.hpp"

namespace pcflow {

// body(i, ball) for every point i of the tree, ball = the points within
// `radius` of it (itself included), in the tree's own order, or its nearest
// maxNeighbors by distance when that is not 0. Points are visited in the
// tree's leaf order, in parallel; a ball's order is the same at any thread
// count. Progress counts points.
template <class Body>
void forEachBall(const KdTree& tree, double radius, std::size_t maxNeighbors, Body&& body,
                 const ProgressFn& progress = {}) {
  const Positions points = tree.points();
  const std::span<const Index> order = tree.leafOrder();
  parallelFor(points.size(), [&](std::size_t slot) {
    const Index i = order[slot];
    thread_local std::vector<Index> ball;
    thread_local std::vector<double> sqDistances;
    if (maxNeighbors) tree.radius(points[i], radius, ball, sqDistances, maxNeighbors);
    else tree.radiusUnordered(points[i], radius, ball);
    body(i, std::span<const Index>(ball));
  }, progress);
}

}  // namespace pcflow
