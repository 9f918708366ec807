#include "pcflow/geometry/normals/scale_space_orientation.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>

#include "pcflow/geometry/fits/plane_fit.hpp"
#include "pcflow/geometry/neighborhoods/kd_tree.hpp"
#include "pcflow/geometry/parallel.hpp"
#include "pcflow/geometry/smoothing/projection_filter.hpp"
#include "pcflow/geometry/progress_batch.hpp"

namespace pcflow {

Orientation orientByScaleSpace(Positions points, std::span<const Vec3> normals, const ScaleSpaceOptions& options,
                               const ProgressFn& progress) {
  const std::size_t n = points.size();
  if (normals.size() != n)
    throw std::invalid_argument("orientByScaleSpace: " + std::to_string(n) + " points and " +
                                std::to_string(normals.size()) + " normals");
  if (!(options.threshold > 0 && options.threshold < 1))
    throw std::invalid_argument("orientByScaleSpace: the threshold t must lie in (0, 1)");
  if (!(options.alpha > 1) || !std::isfinite(options.alpha))
    throw std::invalid_argument("orientByScaleSpace: alpha must be a finite number above 1");

  // 1-2: the smoothed cloud and its PCA normals over B(p, r)
  const std::vector<Vec3> smoothed =
      projectionFilter(points, options.radius, options.iterations, options.maxNeighbors, progress);
  const NeighborLists balls = radiusAll(smoothed, options.radius, options.maxNeighbors, true, progress);
  std::vector<Vec3> smooth(n, Vec3::Zero());
  std::vector<double> variation(n, std::numeric_limits<double>::infinity());
  parallelFor(n, [&](std::size_t i) {
    PlaneFit fit;
    fit.init(smoothed[i]);
    for (Index j : balls.of(i)) fit.add(smoothed[j], 1.0);
    if (fit.finalize() == FitStatus::undefined) return;
    smooth[i] = fit.normal();
    variation[i] = fit.surfaceVariation();
  }, progress);

  Orientation result;
  std::vector<char> oriented(n, 0);
  // steps 3-4 count the points as they are oriented, and the rest at the end
  ProgressBatch orienting(progress);
  std::size_t orientedCount = 0;
  // Algorithm 1: p's sign from its oriented neighbors, when they agree enough
  auto orientFromNeighbors = [&](std::size_t p, std::span<const Index> neighbors) {
    if (oriented[p] || !isUsableNormal(smooth[p])) return false;
    Vec3 sum = Vec3::Zero();
    for (Index j : neighbors)
      if (oriented[j]) sum += smooth[j];
    if (!(sum.squaredNorm() > 0)) return false;
    const double agreement = sum.normalized().dot(smooth[p]);
    if (agreement * agreement <= options.threshold) return false;
    if (agreement < 0) smooth[p] = -smooth[p];
    oriented[p] = 1;
    return true;
  };
  auto markOriented = [&] {
    ++orientedCount;
    orienting.add();
  };

  std::vector<Index> found;
  std::vector<double> sqDistances;
  // 3: seeds in the flattest places first (ties: the lowest index)
  std::vector<Index> flattest;
  for (std::size_t i = 0; i < n; ++i)
    if (isUsableNormal(smooth[i])) flattest.push_back(static_cast<Index>(i));
  std::size_t comparisons = 0;
  std::stable_sort(flattest.begin(), flattest.end(), checkedLess(progress, comparisons, [&](Index a, Index b) {
                     return variation[a] < variation[b];
                   }));
  // one seed per region: a point none of whose neighbors is oriented yet
  for (Index seed : flattest) {
    orienting.step();
    if (oriented[seed]) continue;
    const auto near = balls.of(seed);
    if (std::any_of(near.begin(), near.end(), [&](Index j) { return oriented[j] != 0; })) continue;
    ++result.components;
    if (smooth[seed].z() < 0) smooth[seed] = -smooth[seed];
    oriented[seed] = 1;
    markOriented();
    std::deque<Index> queue(near.begin(), near.end());
    while (!queue.empty()) {
      const Index p = queue.front();
      queue.pop_front();
      if (!orientFromNeighbors(p, balls.of(p))) {
        orienting.step();
        continue;
      }
      markOriented();
      for (Index j : balls.of(p))
        if (!oriented[j]) queue.push_back(j);
    }
  }
  // 4: larger radii for the points left beside oriented ones (their
  // neighbors disagreed too much), while rounds make progress
  std::vector<Index> left;
  for (std::size_t p = 0; p < n; ++p)
    if (!oriented[p] && isUsableNormal(smooth[p])) left.push_back(static_cast<Index>(p));
  // Queries in wider balls take tens of microseconds: a call every 256.
  // The tree is built only when some point is left.
  std::optional<KdTree> tree;
  if (!left.empty()) tree.emplace(smoothed, KdTree::defaultLeafSize, progress);
  ProgressBatch growing(progress, 256);
  double radius = options.radius;
  for (std::size_t round = 0; round < options.maxGrowth && !left.empty(); ++round) {
    radius *= options.alpha;
    std::vector<Index> still;
    for (Index p : left) {
      tree->radius(smoothed[p], radius, found, sqDistances, options.maxNeighbors);
      if (orientFromNeighbors(p, found)) {
        ++orientedCount;
        growing.add();
      } else {
        still.push_back(p);
        growing.step();
      }
    }
    if (still.size() == left.size()) break;
    left = std::move(still);
  }
  growing.finish();
  orienting.add(n - orientedCount);
  orienting.finish();

  // 5: back to scale 0
  result.normals.assign(normals.begin(), normals.end());
  for (std::size_t i = 0; i < n; ++i) {
    Vec3& normal = result.normals[i];
    if (!oriented[i] || !isUsableNormal(normal)) {
      ++result.unoriented;
      continue;
    }
    if (normal.dot(smooth[i]) < 0) {
      normal = -normal;
      ++result.flipped;
    }
  }
  return result;
}

}  // namespace pcflow
