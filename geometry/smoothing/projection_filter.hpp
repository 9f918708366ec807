// Mean curvature motion on a raw point set (Digne, Morel et al., "Scale space
// meshing of raw data point sets", §2-3, Theorem 2): each step projects every
// point onto the regression plane of its neighbors within radius r,
//   p <- p - ((p - O) . v) v,    O, v: weighted centroid and normal of PCA on B(p, r),
// which moves it by H r^2 / 4 along the normal (H the mean curvature). §3
// weighs each neighbor q by w(q) = 1 / #B(q, r), so that an uneven sampling
// counts as a uniform measure. Points keep their index, so anything computed
// on the smoothed cloud transports back to the raw one (BackTrack).
#pragma once
#include <cstddef>
#include <span>
#include <vector>

#include "pcflow/geometry/progress.hpp"
#include "pcflow/geometry/types.hpp"

namespace pcflow {

struct ProjectionFilterOptions {
  double radius = 0;           // r: positive and finite
  std::size_t iterations = 4;  // steps
  // > 0: each ball keeps only its nearest that many.
  std::size_t maxNeighbors = 0;
  // w(q) per point (densityWeights gives the paper's); empty: every weight 1.
  std::span<const double> weights{};
};

// The positions after 0, 1, ..., iterations steps: steps[0] is the input.
// A point whose ball holds fewer than 3 points, or whose neighbors are
// collinear, stays where it is for that step. Parallel and deterministic.
// std::invalid_argument for a radius that is not positive and finite, a
// non-finite point, or weights of another size. Progress counts points, n
// per step (iterations * n in all).
std::vector<std::vector<Vec3>> projectionFilterSteps(Positions points, const ProjectionFilterOptions& options,
                                                     const ProgressFn& progress = {});

// The last step only, unweighted (what scale-space orientation smooths with).
std::vector<Vec3> projectionFilter(Positions points, double radius, std::size_t iterations,
                                   std::size_t maxNeighbors = 0, const ProgressFn& progress = {});

// #B(p, r) of every point: the points within r, itself included (at most
// maxNeighbors when that is not 0). Parallel; progress counts points.
std::vector<std::size_t> ballSizes(Positions points, double radius, std::size_t maxNeighbors = 0,
                                   const ProgressFn& progress = {});

// §3: w(q) = 1 / #B(q, r), from ballSizes.
std::vector<double> densityWeights(std::span<const std::size_t> ballSizes);

}  // namespace pcflow
