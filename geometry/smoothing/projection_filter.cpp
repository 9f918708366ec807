#include "pcflow/geometry/smoothing/projection_filter.hpp"

#include <stdexcept>
#include <string>

#include "pcflow/geometry/fits/ball_plane_fits.hpp"
#include "pcflow/geometry/neighborhoods/each_ball.hpp"

namespace pcflow {

// One projection of every point of `current` on its ball's weighted
// regression plane.
static std::vector<Vec3> projectOnce(const std::vector<Vec3>& current, const ProjectionFilterOptions& options,
                                     const ProgressFn& progress) {
  const KdTree tree(current, KdTree::defaultLeafSize, progress);
  std::vector<Vec3> next(current);
  forEachBallPlane(tree, options.radius, options.maxNeighbors, options.weights, [&](Index i, const PlaneFit& fit) {
    if (fit.status() == FitStatus::undefined) return;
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
  std::vector<std::size_t> sizes(points.size());
  forEachBall(tree, radius, maxNeighbors, [&](Index i, std::span<const Index> ball) { sizes[i] = ball.size(); },
              progress);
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
