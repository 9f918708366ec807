#include "pcflow/geometry/neighborhoods/grown_neighborhoods.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "pcflow/geometry/neighborhoods/kd_tree.hpp"
#include "pcflow/geometry/parallel.hpp"

namespace pcflow {

static void checkGrown(const GrownOptions& options) {
  if (!(options.radius > 0) || !std::isfinite(options.radius))
    throw std::invalid_argument("grown neighborhoods: the radius must be positive and finite, got " +
                                std::to_string(options.radius));
}

NeighborLists grownAll(Positions points, const GrownOptions& options, const ProgressFn& progress) {
  checkGrown(options);
  return grownAll(KdTree(points, KdTree::defaultLeafSize, progress), options, progress);
}

NeighborLists grownAll(const KdTree& tree, const GrownOptions& options, const ProgressFn& progress) {
  checkGrown(options);
  const Positions points = tree.points();
  const std::size_t n = points.size();
  const NeighborLists steps = knnAll(tree, {.k = options.kSeed, .includeSelf = false});
  const double sqRadius = options.radius * options.radius;

  std::vector<std::vector<std::pair<double, Index>>> lists(n);
  parallelFor(n, [&](std::size_t q) {
    // `seen` marks the points taken in for this query; a thread's marks are
    // cleared after each query, so the vector is reused without refilling.
    thread_local std::vector<char> seen;
    thread_local std::vector<Index> taken;
    if (seen.size() != n) seen.assign(n, 0);
    taken.clear();
    const Vec3& centre = points[q];
    auto take = [&](Index p) {
      if (seen[p]) return;
      seen[p] = 1;
      if ((points[p] - centre).squaredNorm() <= sqRadius) taken.push_back(p);
    };
    seen[q] = 1;  // never grown into; added below when includeSelf
    for (Index p : steps.of(q)) take(p);
    for (std::size_t next = 0; next < taken.size(); ++next)
      for (Index p : steps.of(taken[next])) take(p);
    // a point outside the ball is marked too, so it is tested once; clear all
    for (std::size_t next = 0; next < taken.size(); ++next)
      for (Index p : steps.of(taken[next])) seen[p] = 0;
    for (Index p : steps.of(q)) seen[p] = 0;
    seen[q] = 0;

    auto& list = lists[q];
    list.reserve(taken.size() + 1);
    if (options.includeSelf) list.emplace_back(0.0, static_cast<Index>(q));
    for (Index p : taken) list.emplace_back((points[p] - centre).squaredNorm(), p);
    std::sort(list.begin(), list.end());
    if (options.maxNeighbors > 0 && list.size() > options.maxNeighbors) list.resize(options.maxNeighbors);
  }, progress, 256);

  NeighborLists result;
  result.offsets.assign(n + 1, 0);
  for (std::size_t q = 0; q < n; ++q) result.offsets[q + 1] = result.offsets[q] + lists[q].size();
  result.indices.resize(result.offsets.back());
  for (std::size_t q = 0; q < n; ++q)
    for (std::size_t j = 0; j < lists[q].size(); ++j) result.indices[result.offsets[q] + j] = lists[q][j].second;
  return result;
}

}  // namespace pcflow
