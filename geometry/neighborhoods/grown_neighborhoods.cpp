#include "pcflow/geometry/neighborhoods/grown_neighborhoods.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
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

  // indices only: the distances are needed for the sort, not kept
  std::vector<std::vector<Index>> lists(n);
  parallelFor(n, [&](std::size_t q) {
    // `seen` marks the points met for this query; a thread's marks are
    // cleared after each query, so the vector is reused without refilling.
    thread_local std::vector<char> seen;
    thread_local std::vector<Index> met;
    thread_local std::vector<std::pair<double, Index>> taken;
    if (seen.size() != n) seen.assign(n, 0);
    met.clear();
    taken.clear();
    const Vec3& centre = points[q];
    auto squaredDistance = [&](Index p) { return (points[p] - centre).squaredNorm(); };
    seen[q] = 1;  // never grown into; added below when includeSelf
    met.push_back(static_cast<Index>(q));
    const std::size_t others = options.maxNeighbors == 0 ? n : options.maxNeighbors - (options.includeSelf ? 1 : 0);
    if (options.maxNeighbors == 0) {
      // breadth-first: every point of the ball reachable by steps
      auto take = [&](Index p) {
        if (seen[p]) return;
        seen[p] = 1;
        met.push_back(p);
        if (const double d = squaredDistance(p); d <= sqRadius) taken.emplace_back(d, p);
      };
      for (Index p : steps.of(q)) take(p);
      for (std::size_t next = 0; next < taken.size(); ++next)
        for (Index p : steps.of(taken[next].second)) take(p);
    } else {
      // best-first: the reachable point nearest q next, until the cap; a
      // near point is reached through nearer ones, so this is the cap's
      // nearest of the breadth-first set whenever they are (always when
      // the cap is at most kSeed + 1: q's steps are its nearest points)
      thread_local std::vector<std::pair<double, Index>> frontier;  // a min-heap
      frontier.clear();
      auto meet = [&](Index p) {
        if (seen[p]) return;
        seen[p] = 1;
        met.push_back(p);
        if (const double d = squaredDistance(p); d <= sqRadius) {
          frontier.emplace_back(d, p);
          std::push_heap(frontier.begin(), frontier.end(), std::greater<>());
        }
      };
      for (Index p : steps.of(q)) meet(p);
      while (!frontier.empty() && taken.size() < others) {
        std::pop_heap(frontier.begin(), frontier.end(), std::greater<>());
        taken.push_back(frontier.back());
        frontier.pop_back();
        for (Index p : steps.of(taken.back().second)) meet(p);
      }
    }
    for (Index p : met) seen[p] = 0;

    std::sort(taken.begin(), taken.end());
    if (taken.size() > others) taken.resize(others);
    auto& list = lists[q];
    list.reserve(taken.size() + 1);
    if (options.includeSelf) list.push_back(static_cast<Index>(q));
    for (const auto& [distance, p] : taken) list.push_back(p);
  }, progress, 256);

  NeighborLists result;
  result.offsets.assign(n + 1, 0);
  for (std::size_t q = 0; q < n; ++q) result.offsets[q + 1] = result.offsets[q] + lists[q].size();
  result.indices.resize(result.offsets.back());
  for (std::size_t q = 0; q < n; ++q)
    std::copy(lists[q].begin(), lists[q].end(), result.indices.begin() + static_cast<std::ptrdiff_t>(result.offsets[q]));
  return result;
}

}  // namespace pcflow
