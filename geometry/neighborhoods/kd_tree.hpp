// Exact nearest-neighbor queries on a cloud (a k-d tree over nanoflann, which
// stays out of this header), and the all-points queries behind the KNN and
// RadiusGraph nodes.
//
// Every answer is exact and deterministic: neighbors come sorted by (squared
// distance, then index), ties included, so the point kept at the k-th place
// among equally distant candidates is always the one with the smallest index,
// whatever the tree's shape or the thread count. Squared distances are
// computed as dx*dx + dy*dy + dz*dz, in that order.
#pragma once
#include <cstddef>
#include <limits>
#include <memory>
#include <span>
#include <vector>

#include "pcflow/geometry/neighborhoods/neighbor_lists.hpp"
#include "pcflow/geometry/progress.hpp"
#include "pcflow/geometry/types.hpp"

namespace pcflow {

struct KnnOptions {
  // Neighbors per point: every list has exactly k entries. 1 <= k < number of
  // points, in both modes (so that switching includeSelf never changes which
  // clouds are accepted); std::invalid_argument otherwise.
  std::size_t k = 16;
  // true: the point itself is one of its k neighbors (first, at distance 0,
  // unless exact duplicates with smaller indices tie with it). false: its own
  // index is left out; its exact duplicates stay, at distance 0.
  bool includeSelf = true;
};

// The k nearest neighbors of every point, in parallel. Progress counts points
// (n in all); the tree's build only checks for cancellation (see KdTree).
// std::invalid_argument for a non-finite point, as KdTree.
NeighborLists knnAll(Positions points, const KnnOptions& options, const ProgressFn& progress = {});

// Every point within `radius` (squared distance <= radius^2) of every point,
// in parallel; each list keeps only its `maxNeighbors` nearest when that is
// not 0. With includeSelf the point itself is in its list (at distance 0).
// Progress counts points, n in all, as knnAll.
// std::invalid_argument if radius is not a positive finite number.
NeighborLists radiusAll(Positions points, double radius, std::size_t maxNeighbors = 0,
                        bool includeSelf = true, const ProgressFn& progress = {});

class KdTree;
// The same on a tree already built over the points (a cloud's tree, shared
// by the nodes that search it): identical lists, without building another.
NeighborLists knnAll(const KdTree& tree, const KnnOptions& options, const ProgressFn& progress = {});
NeighborLists radiusAll(const KdTree& tree, double radius, std::size_t maxNeighbors = 0, bool includeSelf = true,
                        const ProgressFn& progress = {});

class KdTree {
 public:
  // "No point": the default for the `excluded` arguments.
  static constexpr Index noIndex = std::numeric_limits<Index>::max();

  // Points per leaf, chosen by measurement: 10^6 uniform points of a sphere,
  // k-NN queries in leaf order, one thread, CPU time of interleaved batches
  // relative to nanoflann's default of 10. For k = 16: leaf 8 1.024, 12 0.986,
  // 16 0.987, 20 0.980, 24 0.988, 32 1.002; k = 6 and k = 32 alike (leaf 16:
  // 0.990 and 0.975). The optimum is flat from 12 to 24, and 16 is within 1%
  // of the best for k from 6 to 32; building takes 0.41 s at 16, 0.45 s at 10.
  static constexpr std::size_t defaultLeafSize = 16;

  // Builds the tree. `points` is borrowed: it must outlive the tree and not
  // change. std::invalid_argument if a coordinate is NaN or infinite (such a
  // point has no neighbors to speak of); at most 2^32 - 2 points (Index is
  // 32 bits, noIndex is reserved), std::length_error beyond. `progress` is
  // called with 0 items every few milliseconds of the build, a chance to
  // cancel (building 10^7 points takes seconds).
  explicit KdTree(Positions points, std::size_t leafSize = defaultLeafSize, const ProgressFn& progress = {});
  ~KdTree();
  KdTree(KdTree&&) noexcept;
  KdTree& operator=(KdTree&&) noexcept;
  KdTree(const KdTree&) = delete;
  KdTree& operator=(const KdTree&) = delete;

  std::size_t size() const;
  Positions points() const;

  // Point indices in the tree's leaf order. Queries issued in this order hit
  // the same leaves one after another, as knnAll and radiusAll do.
  std::span<const Index> leafOrder() const;

  // The min(k, available) nearest points to `query`, where `excluded` (if it
  // is not noIndex) is not available. Exact duplicates of the query are
  // genuine neighbors at distance 0.
  void knn(const Vec3& query, std::size_t k, std::vector<Index>& outIdx,
           std::vector<double>& outSqDist, Index excluded = noIndex) const;

  // The min(k, available) nearest points at a positive distance from
  // `query`: every point at the query's exact position (duplicates, and the
  // query itself when it is in the cloud) is skipped.
  void knnDistinct(const Vec3& query, std::size_t k, std::vector<Index>& outIdx,
                   std::vector<double>& outSqDist) const;

  // Every point with squared distance <= radius^2 (the closed ball of eq. 57),
  // nearest first; only the `maxNeighbors` nearest of them when it is not 0.
  // std::invalid_argument if radius is not a positive finite number.
  void radius(const Vec3& query, double radius, std::vector<Index>& outIdx,
              std::vector<double>& outSqDist, std::size_t maxNeighbors = 0,
              Index excluded = noIndex) const;
  // The same points (no cap), in the order the tree visits them: not by
  // distance, but the same for the same tree at any thread count. For sums
  // over a ball (a plane fit), which need a fixed order and no sort.
  void radiusUnordered(const Vec3& query, double radius, std::vector<Index>& outIdx) const;

 private:
  struct Impl;
  friend NeighborLists knnAll(const KdTree&, const KnnOptions&, const ProgressFn&);
  friend NeighborLists radiusAll(const KdTree&, double, std::size_t, bool, const ProgressFn&);
  std::unique_ptr<Impl> impl_;
};

}  // namespace pcflow
