// Scale-space smoothing of a raw point set (Digne, Morel et al. §2-3, §5):
// the points with too few neighbors go, the others are projected
// `iterations` times on the weighted regression planes of their balls
// (projectionFilterSteps, w(q) = 1 / #B(q, r)), every step is kept, and the
// last step's motion gives the mean curvature (Theorem 2):
//   T_r(P) - P = -H r^2 / 4 n   =>   H = -4 (T_r(P) - P) . n / r^2.
#pragma once
#include <cstddef>
#include <span>
#include <vector>

#include "pcflow/geometry/progress.hpp"
#include "pcflow/geometry/types.hpp"

namespace pcflow {

struct MeanCurvatureMotionOptions {
  double radius = 0;           // r: positive and finite
  std::size_t iterations = 4;  // >= 1
  // §5: a point needs at least this many neighbors (itself not counted) in
  // B(p, r) on the input, or it is removed (the regression plane needs 3).
  std::size_t minNeighbors = 3;
  bool densityWeights = true;  // §3's w(q) = 1 / #B(q, r), counted on the input
};

struct MeanCurvatureMotion {
  std::vector<Index> kept;                // the input rows kept, increasing
  std::vector<std::vector<Vec3>> steps;   // steps[t]: the kept points after t steps
  // H at each kept point from the last step's motion: signed by
  // `orientation` (positive where the surface bends away from it: +1/R on a
  // sphere with outward normals), else its magnitude 4 |T_r(P) - P| / r^2.
  std::vector<double> meanCurvature;
  std::size_t removed() const { return inputSize - kept.size(); }
  std::size_t inputSize = 0;
};

// std::invalid_argument for a radius that is not positive and finite,
// iterations 0, a non-finite point, or an orientation of another size.
// Parallel, deterministic at any thread count. Progress counts points:
// (iterations + 1) n (the ball counts, then each step).
MeanCurvatureMotion meanCurvatureMotion(Positions points, const MeanCurvatureMotionOptions& options,
                                        std::span<const Vec3> orientation = {}, const ProgressFn& progress = {});
inline std::size_t meanCurvatureMotionWork(std::size_t pointCount, const MeanCurvatureMotionOptions& options) {
  return (options.iterations + 1) * pointCount;
}

}  // namespace pcflow
