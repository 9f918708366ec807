#include "pcflow/geometry/smoothing/projection_filter.hpp"

#include <stdexcept>
#include <string>

#include "pcflow/geometry/fits/plane_fit.hpp"
#include "pcflow/geometry/neighborhoods/kd_tree.hpp"
#include "pcflow/geometry/parallel.hpp"

namespace pcflow {

// One projection of every point of `current` on its ball's weighted
// regression plane.
static std::vector<Vec3> projectOnce(const std::vector<Vec3>& current, const ProjectionFilterOptions& options,
                                     const ProgressFn& progress) {
  // Each ball is searched, fitted and dropped: no step holds all the balls
  // at once (at 128 neighbors that would be 1.5 kB a point).
  const KdTree tree(current, KdTree::defaultLeafSize, progress);
  const std::span<const Index> order = tree.leafOrder();
  const bool weighted = !options.weights.empty();
  std::vector<Vec3> next(current.size());
  parallelFor(current.size(), [&](std::size_t slot) {
    const Index i = order[slot];
    thread_local std::vector<Index> ball;
    thread_local std::vector<double> sqDistances;
    tree.radius(current[i], options.radius, ball, sqDistances, options.maxNeighbors);
    PlaneFit fit;
    fit.init(current[i]);
    for (Index j : ball) fit.add(current[j], weighted ? options.weights[j] : 1.0);
    next[i] = current[i];
    if (fit.finalize() == FitStatus::undefined) return;
    // Digne Thm 2: the projection onto the regression plane, p - ((p - O) . v) v
    next[i] -= (current[i] - fit.centroid()).dot(fit.normal()) * fit.normal();
  }, progress);
  return next;
}

std::vector<std::vector<Vec3>> projectionFilterSteps(Positions points, const ProjectionFilterOptions& options,
                                                     const ProgressFn& progress) {
  if (!options.weights.empty() && options.weights.size() != points.size())
    throw std::invalid_argument("projectionFilterSteps: " + std::to_string(options.weights.size()) +
                                " weights for " + std::to_string(points.size()) + " points");
  std::vector<std::vector<Vec3>> steps;
  steps.reserve(options.iterations + 1);
  steps.emplace_back(points.begin(), points.end());
  for (std::size_t step = 0; step < options.iterations; ++step)
    steps.push_back(projectOnce(steps.back(), options, progress));
  return steps;
}

std::vector<Vec3> projectionFilter(Positions points, double radius, std::size_t iterations,
                                   std::size_t maxNeighbors, const ProgressFn& progress) {
  const ProjectionFilterOptions options{.radius = radius, .iterations = 0, .maxNeighbors = maxNeighbors};
  std::vector<Vec3> current(points.begin(), points.end());
  for (std::size_t step = 0; step < iterations; ++step) current = projectOnce(current, options, progress);
  return current;
}

std::vector<std::size_t> ballSizes(Positions points, double radius, std::size_t maxNeighbors,
                                   const ProgressFn& progress) {
  const KdTree tree(points, KdTree::defaultLeafSize, progress);
  const std::span<const Index> order = tree.leafOrder();
  std::vector<std::size_t> sizes(points.size());
  parallelFor(points.size(), [&](std::size_t slot) {
    const Index i = order[slot];
    thread_local std::vector<Index> ball;
    thread_local std::vector<double> sqDistances;
    tree.radius(points[i], radius, ball, sqDistances, maxNeighbors);
    sizes[i] = ball.size();
  }, progress);
  return sizes;
}

std::vector<double> densityWeights(std::span<const std::size_t> ballSizes) {
  std::vector<double> weights(ballSizes.size());
  // Digne §3: w(q) = 1 / #B(q, r), so that sum over B(p, r) of w(q) ~ 1
  for (std::size_t i = 0; i < ballSizes.size(); ++i)
    weights[i] = ballSizes[i] ? 1.0 / static_cast<double>(ballSizes[i]) : 0.0;
  return weights;
}

}  // namespace pcflow
