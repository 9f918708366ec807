#include "pcflow/geometry/neighborhoods/kd_tree.hpp"

#include <nanoflann.hpp>

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

#include "pcflow/geometry/parallel.hpp"
#include "pcflow/geometry/progress_batch.hpp"

namespace pcflow {
namespace {

// The one squared distance of this file: dx*dx + dy*dy + dz*dz, left to right.
inline double sqDistance(const double* a, const Vec3& b) {
  const double dx = a[0] - b[0];
  const double dy = a[1] - b[1];
  const double dz = a[2] - b[2];
  return dx * dx + dy * dy + dz * dz;
}

// (distance, index) lexicographic order, the order of every neighbor list.
inline bool before(double distA, Index idxA, double distB, Index idxB) {
  return distA < distB || (distA == distB && idxA < idxB);
}

// nanoflann visits a leaf's point when `dist < worstDist()` and a subtree
// when its lower bound `mindist <= worstDist()`; the bound is accumulated
// incrementally down the tree and may exceed the exact distance of a point
// in that subtree by a few ulps per level. Reporting a worst distance raised
// by 1e-12 relative (and by the smallest double, so that 0 admits 0) lets
// every candidate that ties the current worst through both tests; addPoint
// then decides exactly.
inline double admitting(double sqDist) {
  return sqDist + sqDist * 1e-12 + std::numeric_limits<double>::denorm_min();
}

// The build's chance to cancel. nanoflann reads coordinates through
// kdtree_get_pt only while it builds (the queries go through SqEuclidean),
// and a build reads each point about 3 log2(n / leaf) times, so a call every
// 2^20 reads is one every few milliseconds, without a count of the build's
// items.
struct BuildCheck {
  const ProgressFn& progress;
  std::size_t reads = 0;
  static constexpr std::size_t readsPerCall = std::size_t{1} << 20;
  void read() {
    if (++reads % readsPerCall == 0) progress(0);
  }
};

// The cloud as nanoflann sees it. Built on the input order, then switched to
// a copy in leaf order (see Impl) so that a leaf's points are contiguous.
struct CloudAdaptor {
  const Vec3* data = nullptr;
  std::size_t count = 0;
  BuildCheck* build = nullptr;  // while building, when someone listens

  std::size_t kdtree_get_point_count() const { return count; }
  double kdtree_get_pt(Index idx, int dim) const {
    if (build) build->read();
    return data[idx][dim];
  }
  template <class BoundingBox>
  bool kdtree_get_bbox(BoundingBox&) const { return false; }
};

// nanoflann's metric interface, with sqDistance as the distance.
struct SqEuclidean {
  using ElementType = double;
  using DistanceType = double;
  const CloudAdaptor& cloud;
  explicit SqEuclidean(const CloudAdaptor& adaptor) : cloud(adaptor) {}
  double evalMetric(const double* a, Index slot, std::size_t) const {
    return sqDistance(a, cloud.data[slot]);
  }
  double accum_dist(double a, double b, std::size_t) const { return (a - b) * (a - b); }
};

using NanoflannTree = nanoflann::KDTreeSingleIndexAdaptor<SqEuclidean, CloudAdaptor, 3, Index>;

// The k smallest (distance, index) pairs, kept sorted in caller storage by
// insertion: k is small (tens), so this beats a heap. Points beyond
// maxSqDist, the excluded index and (optionally) points at distance 0 are
// never admitted.
class NearestSet {
 public:
  NearestSet(Index* indices, double* sqDists, std::size_t capacity, const Index* slotToIndex,
             double maxSqDist, Index excluded, bool skipCoincident)
      : indices_(indices),
        sqDists_(sqDists),
        capacity_(capacity),
        slotToIndex_(slotToIndex),
        maxSqDist_(maxSqDist),
        worst_(admitting(maxSqDist)),
        excluded_(excluded),
        skipCoincident_(skipCoincident) {}

  std::size_t size() const { return count_; }
  bool full() const { return count_ == capacity_; }
  double worstDist() const { return worst_; }

  bool addPoint(double sqDist, Index slot) {
    const Index index = slotToIndex_[slot];
    if (sqDist > maxSqDist_ || index == excluded_ || (skipCoincident_ && sqDist == 0.0))
      return true;
    std::size_t pos = count_;
    if (count_ == capacity_) {
      if (!before(sqDist, index, sqDists_[capacity_ - 1], indices_[capacity_ - 1])) return true;
      pos = capacity_ - 1;
    } else {
      ++count_;
    }
    while (pos > 0 && before(sqDist, index, sqDists_[pos - 1], indices_[pos - 1])) {
      sqDists_[pos] = sqDists_[pos - 1];
      indices_[pos] = indices_[pos - 1];
      --pos;
    }
    sqDists_[pos] = sqDist;
    indices_[pos] = index;
    if (count_ == capacity_) worst_ = admitting(sqDists_[capacity_ - 1]);
    return true;
  }

 private:
  Index* indices_;
  double* sqDists_;
  std::size_t capacity_;
  std::size_t count_ = 0;
  const Index* slotToIndex_;
  double maxSqDist_;
  double worst_;
  Index excluded_;
  bool skipCoincident_;
};

// Every (distance, index) pair within maxSqDist, unsorted.
class BallSet {
 public:
  BallSet(std::vector<std::pair<double, Index>>& found, const Index* slotToIndex, double maxSqDist,
          Index excluded)
      : found_(found),
        slotToIndex_(slotToIndex),
        maxSqDist_(maxSqDist),
        worst_(admitting(maxSqDist)),
        excluded_(excluded) {}

  std::size_t size() const { return found_.size(); }
  bool full() const { return true; }
  double worstDist() const { return worst_; }

  bool addPoint(double sqDist, Index slot) {
    const Index index = slotToIndex_[slot];
    if (sqDist <= maxSqDist_ && index != excluded_) found_.emplace_back(sqDist, index);
    return true;
  }

 private:
  std::vector<std::pair<double, Index>>& found_;
  const Index* slotToIndex_;
  double maxSqDist_;
  double worst_;
  Index excluded_;
};

void checkRadius(double radius) {
  if (!(radius > 0) || !std::isfinite(radius))
    throw std::invalid_argument("radius search: the radius must be a positive finite number, got " +
                                std::to_string(radius));
}

}  // namespace

// The tree, and the cloud copied in leaf order: after nanoflann has built on
// the input order, leaf slot s holds input point leafOrder[s]; its index
// array is rewritten to the identity and its adaptor pointed at the copy, so
// a leaf scan reads contiguous memory. Result sets map slots back to input
// indices through leafOrder. Measured on 10^6 sphere points: queries in
// arbitrary order run 1.3x (k = 16) to 1.9x (k = 32) faster than on the
// input layout, knnAll (which queries in leaf order) the same; the copy
// costs 28 bytes per point.
struct KdTree::Impl {
  Positions points;
  CloudAdaptor adaptor;
  std::vector<Vec3> leafPoints;
  std::vector<Index> leafOrder;
  std::unique_ptr<NanoflannTree> tree;

  Impl(Positions cloud, std::size_t leafSize, const ProgressFn& progress) : points(cloud) {
    if (cloud.size() >= static_cast<std::size_t>(noIndex))
      throw std::length_error("KdTree: " + std::to_string(cloud.size()) +
                              " points exceed the 32-bit index range");
    for (std::size_t i = 0; i < cloud.size(); ++i)
      if (!cloud[i].allFinite())
        throw std::invalid_argument("KdTree: point " + std::to_string(i) +
                                    " has a non-finite coordinate; remove such points first");
    adaptor.data = cloud.data();
    adaptor.count = cloud.size();
    std::optional<BuildCheck> check;
    if (progress) adaptor.build = &check.emplace(BuildCheck{progress});
    tree = std::make_unique<NanoflannTree>(
        3, adaptor, nanoflann::KDTreeSingleIndexAdaptorParams(std::max<std::size_t>(leafSize, 1)));
    adaptor.build = nullptr;
    leafOrder = tree->vAcc;
    leafPoints.resize(cloud.size());
    for (std::size_t slot = 0; slot < leafOrder.size(); ++slot) {
      leafPoints[slot] = cloud[leafOrder[slot]];
      tree->vAcc[slot] = static_cast<Index>(slot);
    }
    adaptor.data = leafPoints.data();
  }

  // Fills indices/sqDists (capacity k) and returns how many were found.
  std::size_t nearest(const Vec3& query, std::size_t k, Index* indices, double* sqDists,
                      double maxSqDist, Index excluded, bool skipCoincident) const {
    if (k == 0 || points.empty()) return 0;
    NearestSet found(indices, sqDists, k, leafOrder.data(), maxSqDist, excluded, skipCoincident);
    tree->findNeighbors(found, query.data(), nanoflann::SearchParams());
    return found.size();
  }

  // Every point within maxSqDist, sorted by (distance, index).
  void ball(const Vec3& query, double maxSqDist, Index excluded, std::vector<std::pair<double, Index>>& found,
            bool sorted = true) const {
    found.clear();
    if (points.empty()) return;
    BallSet set(found, leafOrder.data(), maxSqDist, excluded);
    tree->findNeighbors(set, query.data(), nanoflann::SearchParams());
    if (sorted) std::sort(found.begin(), found.end());
  }
};

KdTree::KdTree(Positions points, std::size_t leafSize, const ProgressFn& progress)
    : impl_(std::make_unique<Impl>(points, leafSize, progress)) {}
KdTree::~KdTree() = default;
KdTree::KdTree(KdTree&&) noexcept = default;
KdTree& KdTree::operator=(KdTree&&) noexcept = default;

std::size_t KdTree::size() const { return impl_->points.size(); }
Positions KdTree::points() const { return impl_->points; }
std::span<const Index> KdTree::leafOrder() const { return impl_->leafOrder; }

void KdTree::knn(const Vec3& query, std::size_t k, std::vector<Index>& outIdx,
                 std::vector<double>& outSqDist, Index excluded) const {
  const std::size_t capacity = std::min(k, size());
  outIdx.resize(capacity);
  outSqDist.resize(capacity);
  const std::size_t found =
      impl_->nearest(query, capacity, outIdx.data(), outSqDist.data(),
                     std::numeric_limits<double>::infinity(), excluded, false);
  outIdx.resize(found);
  outSqDist.resize(found);
}

void KdTree::knnDistinct(const Vec3& query, std::size_t k, std::vector<Index>& outIdx,
                         std::vector<double>& outSqDist) const {
  const std::size_t capacity = std::min(k, size());
  outIdx.resize(capacity);
  outSqDist.resize(capacity);
  const std::size_t found =
      impl_->nearest(query, capacity, outIdx.data(), outSqDist.data(),
                     std::numeric_limits<double>::infinity(), noIndex, true);
  outIdx.resize(found);
  outSqDist.resize(found);
}

void KdTree::radius(const Vec3& query, double radius, std::vector<Index>& outIdx,
                    std::vector<double>& outSqDist, std::size_t maxNeighbors,
                    Index excluded) const {
  checkRadius(radius);
  const double sqRadius = radius * radius;
  if (maxNeighbors != 0) {
    const std::size_t capacity = std::min(maxNeighbors, size());
    outIdx.resize(capacity);
    outSqDist.resize(capacity);
    const std::size_t found = impl_->nearest(query, capacity, outIdx.data(), outSqDist.data(),
                                             sqRadius, excluded, false);
    outIdx.resize(found);
    outSqDist.resize(found);
    return;
  }
  thread_local std::vector<std::pair<double, Index>> found;
  impl_->ball(query, sqRadius, excluded, found);
  outIdx.resize(found.size());
  outSqDist.resize(found.size());
  for (std::size_t j = 0; j < found.size(); ++j) {
    outSqDist[j] = found[j].first;
    outIdx[j] = found[j].second;
  }
}

void KdTree::radiusUnordered(const Vec3& query, double radius, std::vector<Index>& outIdx) const {
  checkRadius(radius);
  thread_local std::vector<std::pair<double, Index>> found;
  impl_->ball(query, radius * radius, noIndex, found, false);
  outIdx.resize(found.size());
  for (std::size_t j = 0; j < found.size(); ++j) outIdx[j] = found[j].second;
}

// k neighbors besides the point need k + 1 points (in both includeSelf
// modes, so that switching it never changes which clouds are accepted).
static void checkK(std::size_t k, std::size_t n) {
  if (k == 0) throw std::invalid_argument("KNN: k must be at least 1");
  if (k >= n)
    throw std::invalid_argument("k = " + std::to_string(k) + " needs at least " + std::to_string(k + 1) +
                                " points (k neighbors plus the point itself); the cloud has " + std::to_string(n));
}

NeighborLists knnAll(Positions points, const KnnOptions& options, const ProgressFn& progress) {
  checkK(options.k, points.size());  // before the tree is built
  return knnAll(KdTree(points, KdTree::defaultLeafSize, progress), options, progress);
}

NeighborLists knnAll(const KdTree& tree, const KnnOptions& options, const ProgressFn& progress) {
  const std::size_t n = tree.size();
  const std::size_t k = options.k;
  checkK(k, n);
  const KdTree::Impl& impl = *tree.impl_;
  NeighborLists lists;
  resizeChecked(lists.offsets, n + 1, progress);
  for (std::size_t i = 0; i <= n; ++i) lists.offsets[i] = i * k;
  resizeChecked(lists.indices, n * k, progress);
  const std::span<const Index> order = tree.leafOrder();
  parallelFor(
      n,
      [&](std::size_t slot) {
        const Index i = order[slot];
        const std::size_t begin = std::size_t{i} * k;
        thread_local std::vector<double> sqDistances;
        sqDistances.resize(k);
        impl.nearest(impl.leafPoints[slot], k, lists.indices.data() + begin, sqDistances.data(),
                     std::numeric_limits<double>::infinity(), options.includeSelf ? KdTree::noIndex : i, false);
      },
      progress, 256);
  return lists;
}

NeighborLists radiusAll(Positions points, double radius, std::size_t maxNeighbors,
                        bool includeSelf, const ProgressFn& progress) {
  checkRadius(radius);
  return radiusAll(KdTree(points, KdTree::defaultLeafSize, progress), radius, maxNeighbors, includeSelf, progress);
}

NeighborLists radiusAll(const KdTree& tree, double radius, std::size_t maxNeighbors, bool includeSelf,
                        const ProgressFn& progress) {
  checkRadius(radius);
  const double sqRadius = radius * radius;
  const std::size_t n = tree.size();
  const KdTree::Impl& impl = *tree.impl_;
  const std::span<const Index> order = tree.leafOrder();

  // Blocks of consecutive leaf slots, each filling its own buffers; the lists
  // are then gathered in point order. Neither step depends on the schedule.
  constexpr std::size_t blockSize = 256;
  const std::size_t blockCount = (n + blockSize - 1) / blockSize;
  struct Block {
    std::vector<Index> indices;
  };
  std::vector<Block> blocks(blockCount);
  std::vector<std::size_t> counts, starts;  // starts: position of point i's list in its block
  resizeChecked(counts, n, progress);
  resizeChecked(starts, n, progress);
  parallelFor(
      blockCount,
      [&](std::size_t b) {
        Block& block = blocks[b];
        std::vector<std::pair<double, Index>> found;
        // the maxNeighbors nearest land here first, so that a block's
        // buffers grow by what was found, not by maxNeighbors per point
        std::vector<Index> nearestIndices(maxNeighbors == 0 ? 0 : std::min(maxNeighbors, n));
        std::vector<double> nearestSqDistances(nearestIndices.size());
        const std::size_t end = std::min(n, (b + 1) * blockSize);
        for (std::size_t slot = b * blockSize; slot < end; ++slot) {
          const Index i = order[slot];
          const Index excluded = includeSelf ? KdTree::noIndex : i;
          const std::size_t start = block.indices.size();
          std::size_t count = 0;
          if (maxNeighbors != 0) {
            count = impl.nearest(impl.leafPoints[slot], nearestIndices.size(), nearestIndices.data(),
                                 nearestSqDistances.data(), sqRadius, excluded, false);
            block.indices.insert(block.indices.end(), nearestIndices.begin(), nearestIndices.begin() + static_cast<std::ptrdiff_t>(count));
          } else {
            impl.ball(impl.leafPoints[slot], sqRadius, excluded, found);
            count = found.size();
            for (const auto& hit : found) block.indices.push_back(hit.second);
          }
          starts[i] = start;
          counts[i] = count;
        }
        if (progress) progress(end - b * blockSize);
      },
      {}, 1);

  NeighborLists lists;
  resizeChecked(lists.offsets, n + 1, progress);
  for (std::size_t i = 0; i < n; ++i) lists.offsets[i + 1] = lists.offsets[i] + counts[i];
  resizeChecked(lists.indices, lists.offsets[n], progress);
  std::vector<std::size_t> blockOf;
  resizeChecked(blockOf, n, progress);
  for (std::size_t slot = 0; slot < n; ++slot) blockOf[order[slot]] = slot / blockSize;
  parallelFor(
      n,
      [&](std::size_t i) {
        const Block& block = blocks[blockOf[i]];
        std::copy_n(block.indices.begin() + static_cast<std::ptrdiff_t>(starts[i]), counts[i],
                    lists.indices.begin() + static_cast<std::ptrdiff_t>(lists.offsets[i]));
      },
      cancellationOnly(progress), 65536);
  return lists;
}

}  // namespace pcflow
