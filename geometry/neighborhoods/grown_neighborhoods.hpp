// Growing neighborhoods (Mederos, Velho & de Figueiredo, "Robust smoothing
// of noisy point clouds", §3): a point's neighbors reached from it by short
// steps, inside a ball. Unlike the ball itself, they stop at gaps: across a
// thin slab, or between two sheets of a fold, no step is short enough.
//
// For query point q with the ball B(q, r):
//   1. seed: q's kSeed nearest neighbors that lie in B(q, r);
//   2. grow, breadth-first: for each point p added, add p's kSeed nearest
//      neighbors that lie in B(q, r) and are not in yet.
// The kSeed-nearest-neighbor graph is built once for the whole cloud, so
// growing a neighborhood of m points costs m list reads, not m searches.
#pragma once
#include <cstddef>

#include "pcflow/geometry/neighborhoods/neighbor_lists.hpp"
#include "pcflow/geometry/progress.hpp"
#include "pcflow/geometry/types.hpp"

namespace pcflow {

struct GrownOptions {
  double radius = 0;             // r: the ball the neighborhood grows in
  std::size_t kSeed = 8;         // steps: each point's kSeed nearest neighbors
  // > 0: grow best-first (the reachable point nearest q next) and stop at
  // that many, q included when includeSelf: the same lists as keeping the
  // nearest of the whole grown set whenever each of those is reached
  // through nearer ones (always for maxNeighbors <= kSeed + 1), at the cost
  // of the cap instead of the ball
  std::size_t maxNeighbors = 0;
  bool includeSelf = true;       // q first in its own list, at distance 0
};

// Every point's grown neighborhood, in parallel, each list sorted by
// (distance to q, index) as every NeighborLists. Deterministic.
// std::invalid_argument for a radius that is not positive and finite, kSeed
// 0 or not smaller than the cloud, or a non-finite point.
NeighborLists grownAll(Positions points, const GrownOptions& options, const ProgressFn& progress = {});
// The same on a tree already built over the points.
class KdTree;
NeighborLists grownAll(const KdTree& tree, const GrownOptions& options, const ProgressFn& progress = {});

}  // namespace pcflow
