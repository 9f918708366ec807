#include "pcflow/nodes/cloud_measures.hpp"

#include <atomic>
#include <deque>
#include <memory>
#include <functional>
#include <map>
#include <mutex>

#include "pcflow/geometry/bounding_box.hpp"
#include "pcflow/geometry/neighborhoods/spacing.hpp"

namespace pcflow::nodes {
namespace {

// One cloud's measures, each computed once however many nodes ask at once.
struct Measure {
  std::once_flag once;
  double value = 0;
};
struct Measures {
  Measure spacing, diagonal;
};

// The measures of the last clouds seen, by positions digest: a handful is
// enough for one pipeline's clouds, and an entry is two doubles.
class MeasureMemo {
 public:
  double get(const PointCloud& cloud, Measure Measures::*field, const std::function<double()>& compute) {
    std::shared_ptr<Measures> measures = slot(cloud.positionsDigest());
    Measure& measure = (*measures).*field;
    // outside the memo's lock: a spacing estimate takes a while, and other
    // clouds' measures need not wait for it
    std::call_once(measure.once, [&] {
      measure.value = compute();
      computed_.fetch_add(1);
    });
    return measure.value;
  }

  std::size_t computed() const { return computed_.load(); }

 private:
  std::shared_ptr<Measures> slot(const Digest& key) {
    std::lock_guard lock(mutex_);
    auto [entry, inserted] = entries_.try_emplace(key);
    if (inserted) {
      entry->second = std::make_shared<Measures>();
      order_.push_back(key);
      if (order_.size() > kCapacity) {
        entries_.erase(order_.front());
        order_.pop_front();
      }
    }
    return entry->second;
  }

  static constexpr std::size_t kCapacity = 64;
  std::atomic<std::size_t> computed_{0};
  std::mutex mutex_;
  std::map<Digest, std::shared_ptr<Measures>> entries_;
  std::deque<Digest> order_;
};

MeasureMemo& memo() {
  static MeasureMemo instance;
  return instance;
}

}  // namespace

double cloudSpacing(const PointCloud& cloud) {
  return memo().get(cloud, &Measures::spacing, [&] { return estimateSpacing(cloud.positions()); });
}

double cloudDiagonal(const PointCloud& cloud) {
  return memo().get(cloud, &Measures::diagonal, [&] { return boundingBoxDiagonal(cloud.positions()); });
}

std::size_t cloudMeasuresComputed() { return memo().computed(); }

namespace {
std::atomic<std::size_t> treesBuilt{0};
// A tree with the positions it borrows, so that neither outlives the other.
struct HeldTree {
  std::shared_ptr<const std::vector<Vec3>> positions;
  KdTree tree;
};
}  // namespace

std::shared_ptr<const KdTree> cloudTree(const PointCloud& cloud, const ProgressFn& progress) {
  const auto held = cloud.derivedFromPositions<HeldTree>([&] {
    auto built = std::make_shared<const HeldTree>(
        HeldTree{cloud.sharedPositions(), KdTree(*cloud.sharedPositions(), KdTree::defaultLeafSize, progress)});
    treesBuilt.fetch_add(1);
    return built;
  });
  return std::shared_ptr<const KdTree>(held, &held->tree);
}

std::size_t cloudTreesBuilt() { return treesBuilt.load(); }

}  // namespace pcflow::nodes
