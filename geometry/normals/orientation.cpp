#include "pcflow/geometry/normals/orientation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>

#include "pcflow/geometry/progress_batch.hpp"

namespace pcflow {

namespace {

// The lists reversed: point i's in-neighbors, the points whose lists hold
// i. With the lists themselves (the out-neighbors) they give the symmetric
// graph the tree grows on, without a second copy of the out-edges. Two
// passes over the lists, point by point: the first (counting, and checking
// every index) only gives the chance to cancel, the second reports its
// points, n in all.
NeighborLists reversedLists(const NeighborLists& neighbors, const ProgressFn& progress) {
  const std::size_t n = neighbors.size();
  NeighborLists reversed;
  resizeChecked(reversed.offsets, n + 1, progress, std::size_t{0});
  ProgressBatch counting(progress);
  for (std::size_t j = 0; j < n; ++j) {
    for (Index i : neighbors.of(j)) {
      if (i >= n) throw std::invalid_argument("orientByMst: neighbor index " + std::to_string(i) + " out of range");
      ++reversed.offsets[i + 1];
    }
    counting.step();
  }
  counting.finish();
  for (std::size_t i = 0; i < n; ++i) reversed.offsets[i + 1] += reversed.offsets[i];
  resizeChecked(reversed.indices, neighbors.indices.size(), progress);
  std::vector<std::size_t> fill;
  appendChecked(fill, std::span<const std::size_t>(reversed.offsets).first(n), progress);
  ProgressBatch filling(progress);
  for (std::size_t j = 0; j < n; ++j) {
    for (Index i : neighbors.of(j)) reversed.indices[fill[i]++] = static_cast<Index>(j);
    filling.add();
  }
  filling.finish();
  return reversed;
}

// (z, index) descending: the order in which components are seeded.
bool higher(Positions points, Index a, Index b) {
  return points[a].z() > points[b].z() || (points[a].z() == points[b].z() && a < b);
}

}  // namespace

Orientation orientByMst(Positions points, std::span<const Vec3> normals, const NeighborLists& neighbors,
                        std::optional<std::size_t> seed, const ProgressFn& progress) {
  const std::size_t n = points.size();
  if (normals.size() != n || neighbors.size() != n)
    throw std::invalid_argument("orientByMst: " + std::to_string(n) + " points, " + std::to_string(normals.size()) +
                                " normals and " + std::to_string(neighbors.size()) + " neighbor lists");
  if (seed && (*seed >= n || !isUsableNormal(normals[*seed])))
    throw std::invalid_argument("orientByMst: seed " + std::to_string(*seed) + " is not a point with a normal");

  Orientation result;
  appendChecked(result.normals, normals, progress);
  const NeighborLists incoming = reversedLists(neighbors, progress);
  std::vector<char> done;
  resizeChecked(done, n, progress, char{0});
  for (std::size_t i = 0; i < n; ++i)
    if (!isUsableNormal(normals[i])) {
      done[i] = 1;
      ++result.unoriented;
    }
  // the tree's phase counts every point once: these now, the others as they join a tree
  ProgressBatch settled(progress);
  settled.add(result.unoriented);

  // (cost, point, parent): the cheapest edge into the tree first; ties by point
  // index, then parent. An edge is queued only if it beats the best edge
  // queued so far into its point (`best`): the others could never be taken,
  // since the better one leaves the queue first. The same tree, and on
  // 200k noisy torus points (k = 16, KNN included) 0.91 s against 1.79 s.
  using Edge = std::tuple<double, Index, Index>;
  std::priority_queue<Edge, std::vector<Edge>, std::greater<>> frontier;
  std::vector<std::pair<double, Index>> best;
  resizeChecked(best, n, progress, std::pair<double, Index>(std::numeric_limits<double>::infinity(), 0));
  auto grow = [&](std::size_t root) {
    ++result.components;
    done[root] = 1;
    settled.add();
    // Unusable points are `done` from the start and the point itself is
    // done when it pushes, so neither is ever queued. The order in which
    // edges are offered does not matter: each is judged against best[to]
    // alone, and equal edges are equal tuples.
    auto offer = [&](std::size_t from, Index to) {
      if (done[to]) return;
      const std::pair<double, Index> edge(1 - std::abs(result.normals[from].dot(result.normals[to])),
                                          static_cast<Index>(from));
      if (edge < best[to]) {
        best[to] = edge;
        frontier.emplace(edge.first, to, edge.second);
      }
    };
    auto push = [&](std::size_t from) {
      for (Index to : neighbors.of(from)) offer(from, to);
      for (Index to : incoming.of(from)) offer(from, to);
    };
    push(root);
    while (!frontier.empty()) {
      const auto [cost, point, parent] = frontier.top();
      frontier.pop();
      if (done[point]) {
        settled.step();
        continue;
      }
      done[point] = 1;
      if (result.normals[point].dot(result.normals[parent]) < 0) {
        result.normals[point] = -result.normals[point];
        ++result.flipped;
      }
      push(point);
      settled.add();
    }
  };
  auto turnUp = [&](std::size_t root) {
    if (result.normals[root].z() < 0) {
      result.normals[root] = -result.normals[root];
      ++result.flipped;
    }
  };
  // Each further component from its highest point (ties: the lowest index).
  // The seeds are the points left untouched taken in that order; a tree
  // only ever marks points, so sorting just the points left after the first
  // tree picks the same seeds as sorting them all, and the first tree
  // (without a given seed) starts from the highest point of all.
  if (seed) {
    grow(*seed);
  } else {
    std::optional<Index> top;
    for (std::size_t i = 0; i < n; ++i)
      if (!done[i] && (!top || higher(points, static_cast<Index>(i), *top))) top = static_cast<Index>(i);
    if (top) {
      turnUp(*top);
      grow(*top);
    }
  }
  std::vector<Index> left;
  for (std::size_t i = 0; i < n; ++i)
    if (!done[i]) left.push_back(static_cast<Index>(i));
  std::size_t comparisons = 0;
  std::sort(left.begin(), left.end(),
            checkedLess(progress, comparisons, [&](Index a, Index b) { return higher(points, a, b); }));
  for (Index root : left)
    if (!done[root]) {
      turnUp(root);
      grow(root);
    }
  settled.finish();
  return result;
}

Orientation orientTowardViewpoint(Positions points, std::span<const Vec3> normals, const Vec3& viewpoint) {
  if (normals.size() != points.size())
    throw std::invalid_argument("orientTowardViewpoint: " + std::to_string(points.size()) + " points and " +
                                std::to_string(normals.size()) + " normals");
  Orientation result;
  result.normals.assign(normals.begin(), normals.end());
  result.components = 1;
  for (std::size_t i = 0; i < points.size(); ++i) {
    Vec3& normal = result.normals[i];
    if (!isUsableNormal(normal)) {
      ++result.unoriented;
      continue;
    }
    if (normal.dot(viewpoint - points[i]) < 0) {
      normal = -normal;
      ++result.flipped;
    }
  }
  return result;
}

std::size_t orientLike(std::span<Vec3> normals, std::span<double> signedLengths, std::span<const Vec3> reference) {
  if ((!signedLengths.empty() && signedLengths.size() != normals.size()) || reference.size() != normals.size())
    throw std::invalid_argument("orient like: " + std::to_string(normals.size()) + " normals, " +
                                std::to_string(signedLengths.size()) + " lengths and " +
                                std::to_string(reference.size()) + " reference normals");
  std::size_t flipped = 0;
  for (std::size_t i = 0; i < normals.size(); ++i)
    if (isUsableNormal(normals[i]) && isUsableNormal(reference[i]) && normals[i].dot(reference[i]) < 0) {
      normals[i] = -normals[i];
      if (!signedLengths.empty()) signedLengths[i] = -signedLengths[i];
      ++flipped;
    }
  return flipped;
}

}  // namespace pcflow
