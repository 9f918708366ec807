#include "pcflow/nodes/cloud_measures.hpp"

#include <deque>
#include <functional>
#include <map>
#include <mutex>
#include <optional>

#include "pcflow/geometry/bounding_box.hpp"
#include "pcflow/geometry/spacing.hpp"

namespace pcflow::nodes {
namespace {

struct Measures {
  std::optional<double> spacing, diagonal;
};

// The measures of the last clouds seen, by positions digest: a handful is
// enough for one pipeline's clouds, and an entry is two doubles.
class MeasureMemo {
 public:
  double get(const PointCloud& cloud, std::optional<double> Measures::*field, const std::function<double()>& compute) {
    const Digest key = cloud.positionsDigest();
    {
      std::lock_guard lock(mutex_);
      auto found = entries_.find(key);
      if (found != entries_.end() && found->second.*field) return *(found->second.*field);
    }
    const double value = compute();  // outside the lock: a spacing estimate takes a while
    std::lock_guard lock(mutex_);
    ++computed_;
    auto [entry, inserted] = entries_.try_emplace(key);
    if (inserted) {
      order_.push_back(key);
      if (order_.size() > kCapacity) {
        entries_.erase(order_.front());
        order_.pop_front();
      }
    }
    entry->second.*field = value;
    return value;
  }

  std::size_t computed() {
    std::lock_guard lock(mutex_);
    return computed_;
  }

 private:
  static constexpr std::size_t kCapacity = 64;
  std::size_t computed_ = 0;
  std::mutex mutex_;
  std::map<Digest, Measures> entries_;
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

}  // namespace pcflow::nodes
