#include "pcflow/geometry/smoothing/mean_curvature_motion.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "pcflow/geometry/smoothing/projection_filter.hpp"

namespace pcflow {

MeanCurvatureMotion meanCurvatureMotion(Positions points, const MeanCurvatureMotionOptions& options,
                                        std::span<const Vec3> orientation, const ProgressFn& progress) {
  if (!(options.radius > 0) || !std::isfinite(options.radius))
    throw std::invalid_argument("mean curvature motion: the radius must be positive and finite, got " +
                                std::to_string(options.radius));
  if (options.iterations == 0) throw std::invalid_argument("mean curvature motion: iterations must be at least 1");
  if (!orientation.empty() && orientation.size() != points.size())
    throw std::invalid_argument("mean curvature motion: " + std::to_string(orientation.size()) + " normals for " +
                                std::to_string(points.size()) + " points");
  MeanCurvatureMotion motion;
  motion.inputSize = points.size();
  // §5: points whose ball holds fewer than 3 neighbors are removed
  const std::vector<std::size_t> sizes = ballSizes(points, options.radius, 0, progress);
  std::vector<Vec3> keptPoints;
  std::vector<std::size_t> keptSizes;
  for (std::size_t i = 0; i < points.size(); ++i)
    if (sizes[i] >= options.minNeighbors + 1) {  // the ball holds the point itself
      motion.kept.push_back(static_cast<Index>(i));
      keptPoints.push_back(points[i]);
      keptSizes.push_back(sizes[i]);
    }
  const std::vector<double> weights = options.densityWeights ? densityWeights(keptSizes) : std::vector<double>();
  motion.steps = projectionFilterSteps(
      keptPoints, {.radius = options.radius, .iterations = options.iterations, .weights = weights}, progress);

  const std::vector<Vec3>& last = motion.steps.back();
  const std::vector<Vec3>& before = motion.steps[motion.steps.size() - 2];
  const double scale = 4 / (options.radius * options.radius);
  motion.meanCurvature.resize(motion.kept.size());
  for (std::size_t row = 0; row < motion.kept.size(); ++row) {
    const Vec3 move = last[row] - before[row];
    const Vec3 normal = orientation.empty() ? Vec3::Zero() : orientation[motion.kept[row]];
    // Thm 2: T_r(P) - P = -H r^2 / 4 n
    motion.meanCurvature[row] =
        normal.squaredNorm() > 0 ? -scale * move.dot(normal.normalized()) : scale * move.norm();
  }
  return motion;
}

}  // namespace pcflow
