// The weighted regression plane of every point's radius ball, fitted where
// the ball is searched (forEachBall): what the projection filter and the
// normal transport of scale-space meshing both need. Included by .cpp files
// only (it pulls in TBB).
#pragma once
#include <span>

#include "pcflow/geometry/fits/plane_fit.hpp"
#include "pcflow/geometry/neighborhoods/each_ball.hpp"

namespace pcflow {

// body(i, fit) for every point i of the tree, with the PlaneFit of B(p_i, r)
// finalized (its status may be undefined); neighbor j weighs weights[j], or
// 1 when `weights` is empty; maxNeighbors > 0 keeps the nearest that many.
// The same fits at any thread count (forEachBall's order). Progress counts points.
template <class Body>
void forEachBallPlane(const KdTree& tree, double radius, std::size_t maxNeighbors, std::span<const double> weights,
                      Body&& body, const ProgressFn& progress = {}) {
  const Positions points = tree.points();
  forEachBall(tree, radius, maxNeighbors, [&](Index i, std::span<const Index> ball) {
    PlaneFit fit;
    fit.init(points[i]);
    for (Index j : ball) fit.add(points[j], weights.empty() ? 1.0 : weights[j]);
    fit.finalize();
    body(i, fit);
  }, progress);
}

}  // namespace pcflow
