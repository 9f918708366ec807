#include "pcflow/geometry/smoothing/projection_filter.hpp"

#include "pcflow/geometry/fits/plane_fit.hpp"
#include "pcflow/geometry/neighborhoods/kd_tree.hpp"
#include "pcflow/geometry/parallel.hpp"

namespace pcflow {

std::vector<Vec3> projectionFilter(Positions points, double radius, std::size_t iterations,
                                   std::size_t maxNeighbors, const ProgressFn& progress) {
  std::vector<Vec3> current(points.begin(), points.end());
  for (std::size_t step = 0; step < iterations; ++step) {
    // Each ball is searched, fitted and dropped: no step holds all the
    // balls at once (at 128 neighbors that would be 1.5 kB a point).
    const KdTree tree(current, KdTree::defaultLeafSize, progress);
    const std::span<const Index> order = tree.leafOrder();
    std::vector<Vec3> next(current.size());
    parallelFor(current.size(), [&](std::size_t slot) {
      const Index i = order[slot];
      thread_local std::vector<Index> ball;
      thread_local std::vector<double> sqDistances;
      tree.radius(current[i], radius, ball, sqDistances, maxNeighbors);
      PlaneFit fit;
      fit.init(current[i]);
      for (Index j : ball) fit.add(current[j], 1.0);
      next[i] = current[i];
      if (fit.finalize() == FitStatus::undefined) return;
      // Digne Thm 2: the projection onto the regression plane
      next[i] -= (current[i] - fit.centroid()).dot(fit.normal()) * fit.normal();
    }, progress);
    current = std::move(next);
  }
  return current;
}

}  // namespace pcflow
