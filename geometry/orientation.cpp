#include "pcflow/geometry/orientation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>

namespace pcflow {

namespace {

// The lists reversed: point i's in-neighbors, the points whose lists hold
// i. With the lists themselves (the out-neighbors) they give the symmetric
// graph the tree grows on, without a second copy of the out-edges.
NeighborLists reversedLists(const NeighborLists& neighbors) {
  const std::size_t n = neighbors.size();
  NeighborLists reversed;
  reversed.offsets.assign(n + 1, 0);
  for (Index i : neighbors.indices) ++reversed.offsets[i + 1];
  for (std::size_t i = 0; i < n; ++i) reversed.offsets[i + 1] += reversed.offsets[i];
  reversed.indices.resize(neighbors.indices.size());
  std::vector<std::size_t> fill(reversed.offsets.begin(), reversed.offsets.end() - 1);
  for (std::size_t j = 0; j < n; ++j)
    for (Index i : neighbors.of(j)) reversed.indices[fill[i]++] = static_cast<Index>(j);
  return reversed;
}

}  // namespace

Orientation orientByMst(Positions points, std::span<const Vec3> normals, const NeighborLists& neighbors,
                        std::optional<std::size_t> seed) {
  const std::size_t n = points.size();
  if (normals.size() != n || neighbors.size() != n)
    throw std::invalid_argument("orientByMst: " + std::to_string(n) + " points, " + std::to_string(normals.size()) +
                                " normals and " + std::to_string(neighbors.size()) + " neighbor lists");
  for (Index j : neighbors.indices)
    if (j >= n) throw std::invalid_argument("orientByMst: neighbor index " + std::to_string(j) + " out of range");
  if (seed && (*seed >= n || !isUsableNormal(normals[*seed])))
    throw std::invalid_argument("orientByMst: seed " + std::to_string(*seed) + " is not a point with a normal");

  Orientation result;
  result.normals.assign(normals.begin(), normals.end());
  const NeighborLists incoming = reversedLists(neighbors);
  std::vector<char> done(n, 0);
  for (std::size_t i = 0; i < n; ++i)
    if (!isUsableNormal(normals[i])) {
      done[i] = 1;
      ++result.unoriented;
    }

  // (cost, point, parent): the cheapest edge into the tree first; ties by point
  // index, then parent. An edge is queued only if it beats the best edge
  // queued so far into its point (`best`): the others could never be taken,
  // since the better one leaves the queue first. The same tree, and on
  // 200k noisy torus points (k = 16, KNN included) 0.91 s against 1.79 s.
  using Edge = std::tuple<double, Index, Index>;
  std::priority_queue<Edge, std::vector<Edge>, std::greater<>> frontier;
  std::vector<std::pair<double, Index>> best(n, {std::numeric_limits<double>::infinity(), 0});
  auto grow = [&](std::size_t root) {
    ++result.components;
    done[root] = 1;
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
      if (done[point]) continue;
      done[point] = 1;
      if (result.normals[point].dot(result.normals[parent]) < 0) {
        result.normals[point] = -result.normals[point];
        ++result.flipped;
      }
      push(point);
    }
  };
  auto turnUp = [&](std::size_t root) {
    if (result.normals[root].z() < 0) {
      result.normals[root] = -result.normals[root];
      ++result.flipped;
    }
  };
  if (seed) grow(*seed);
  // every other component from its highest point (ties: the lowest index)
  std::vector<Index> byHeight(n);
  for (std::size_t i = 0; i < n; ++i) byHeight[i] = static_cast<Index>(i);
  std::sort(byHeight.begin(), byHeight.end(), [&](Index a, Index b) {
    return points[a].z() > points[b].z() || (points[a].z() == points[b].z() && a < b);
  });
  for (Index top : byHeight)
    if (!done[top]) {
      turnUp(top);
      grow(top);
    }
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

}  // namespace pcflow
