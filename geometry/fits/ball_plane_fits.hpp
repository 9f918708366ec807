// The weighted regression plane of every point's radius ball, fitted where
// it is searched and then dropped (no neighbor lists are kept: at 30
// neighbors they would be 120 bytes a point): what the projection filter
// and the normal transport of scale-space meshing both need. Included by
// .cpp files only (it pulls in TBB through parallel.hpp).
#pragma once
#include <span>
#include <vector>

#include "pcflow/geometry/fits/plane_fit.hpp"
#include "pcflow/geometry/neighborhoods/kd_tree.hpp"
#include "pcflow/geometry/parallel.hpp"

namespace pcflow {

// body(i, fit) for every point i of the tree, with the PlaneFit of B(p_i, r)
// finalized (its status may be undefined); neighbor j weighs weights[j], or
// 1 when `weights` is empty; maxNeighbors > 0 keeps the nearest that many.
// Points are visited in the tree's leaf order, in parallel; each ball is
// summed in the tree's own order, so the fits are the same at any thread
// count. Progress counts points.
template <class Body>
void forEachBallPlane(const KdTree& tree, double radius, std::size_t maxNeighbors, std::span<const double> weights,
                      Body&& body, const ProgressFn& progress = {}) {
  const Positions points = tree.points();
  const std::span<const Index> order = tree.leafOrder();
  parallelFor(points.size(), [&](std::size_t slot) {
    const Index i = order[slot];
    thread_local std::vector<Index> ball;
    thread_local std::vector<double> sqDistances;
    if (maxNeighbors) tree.radius(points[i], radius, ball, sqDistances, maxNeighbors);
    else tree.radiusUnordered(points[i], radius, ball);
    PlaneFit fit;
    fit.init(points[i]);
    for (Index j : ball) fit.add(points[j], weights.empty() ? 1.0 : weights[j]);
    fit.finalize();
    body(i, fit);
  }, progress);
}

}  // namespace pcflow
