#include "pcflow/geometry/neighborhoods/spacing.hpp"

#include <tbb/parallel_sort.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>
#include <stdexcept>
#include <string>
#include <vector>

#include "pcflow/geometry/neighborhoods/kd_tree.hpp"
#include "pcflow/geometry/parallel.hpp"

namespace pcflow {
namespace {

// The cloud's distinct finite positions, in lexicographic (x, y, z) order.
// A position covers the same area however many points sit on it, so the
// spacing is a property of these; and a tree over them answers "the k-th
// neighbor other than my own position" with one k-query even where a scan
// piled thousands of invalid returns onto (0, 0, 0).
std::vector<Vec3> distinctPositions(Positions points) {
  std::vector<Index> order;
  order.reserve(points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
    if (points[i].allFinite()) order.push_back(static_cast<Index>(i));
  // A strict total order (position, then index), so the parallel sort has a
  // single possible result.
  tbb::parallel_sort(order.begin(), order.end(), [&](Index a, Index b) {
    const Vec3& p = points[a];
    const Vec3& q = points[b];
    if (p.x() != q.x()) return p.x() < q.x();
    if (p.y() != q.y()) return p.y() < q.y();
    if (p.z() != q.z()) return p.z() < q.z();
    return a < b;
  });
  std::vector<Vec3> distinct;
  for (Index i : order)
    if (distinct.empty() || points[i] != distinct.back()) distinct.push_back(points[i]);
  return distinct;
}

}  // namespace

double estimateSpacing(Positions points, const SpacingOptions& options) {
  if (options.k < 1)
    throw std::invalid_argument("estimateSpacing: k must be at least 1, got " +
                                std::to_string(options.k));
  if (options.maxSamples == 0)
    throw std::invalid_argument("estimateSpacing: maxSamples must be at least 1");
  const auto k = static_cast<std::size_t>(options.k);
  const std::size_t n = points.size();
  if (n < k + 1)
    throw std::invalid_argument("estimateSpacing: k = " + std::to_string(k) + " needs at least " +
                                std::to_string(k + 1) +
                                " points (k neighbors plus the point itself); the cloud has " +
                                std::to_string(n));

  if (options.maxPoints > 0 && n > options.maxPoints && options.maxPoints >= k + 1) {
    const std::size_t stride = (n + options.maxPoints - 1) / options.maxPoints;
    std::vector<Vec3> thinned;
    thinned.reserve(n / stride + 1);
    for (std::size_t i = 0; i < n; i += stride) thinned.push_back(points[i]);
    SpacingOptions full = options;
    full.maxPoints = 0;
    return estimateSpacing(thinned, full) *
           std::sqrt(static_cast<double>(thinned.size()) / static_cast<double>(n));
  }
  const std::vector<Vec3> distinct = distinctPositions(points);
  const std::size_t m = distinct.size();
  if (m < k + 1)
    throw std::invalid_argument(
        "estimateSpacing: " +
        (m == 1 ? "all " + std::to_string(n) + " points are at the same position"
                : "the " + std::to_string(n) + " points occupy " + std::to_string(m) +
                      " distinct finite positions, fewer than k + 1 = " + std::to_string(k + 1)) +
        "; the spacing is undefined");

  const KdTree tree(distinct);
  const std::size_t stride = (m + options.maxSamples - 1) / options.maxSamples;
  const std::size_t sampleCount = (m + stride - 1) / stride;
  std::vector<double> sqRadii(sampleCount);  // r_k^2 of each sample
  parallelFor(sampleCount, [&](std::size_t j) {
    thread_local std::vector<Index> indices;
    thread_local std::vector<double> sqDists;
    // The sample's own position is the only one at distance 0: skipped.
    tree.knnDistinct(distinct[j * stride], k, indices, sqDists);
    sqRadii[j] = sqDists.back();
  });

  // Median of r_k^2 (the square root is monotone, so it commutes with the
  // median); for an even count, the mean of the two middle radii.
  const std::size_t middle = sampleCount / 2;
  std::nth_element(sqRadii.begin(), sqRadii.begin() + static_cast<std::ptrdiff_t>(middle),
                   sqRadii.end());
  double medianRadius = std::sqrt(sqRadii[middle]);
  if (sampleCount % 2 == 0) {
    const double below =
        *std::max_element(sqRadii.begin(), sqRadii.begin() + static_cast<std::ptrdiff_t>(middle));
    medianRadius = 0.5 * (medianRadius + std::sqrt(below));
  }
  // pi r_k^2 = k s^2
  return medianRadius * std::sqrt(std::numbers::pi / static_cast<double>(k));
}

}  // namespace pcflow
