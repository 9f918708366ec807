// Progress from serial loops and phases that count no items: calls batched
// so that a hot loop pays a counter, not a std::function call, per step.
// A call with 0 items moves nothing: it is the chance to cancel that a phase
// whose items are not counted (a tree build, a sort) gives.
#pragma once
#include <algorithm>
#include <cstddef>
#include <span>
#include <vector>

#include "pcflow/geometry/progress.hpp"

namespace pcflow {

// For serial loops: steps are counted cheaply and their items reported in
// batches, so that a loop of short steps calls the listener once per
// `batch` steps (the default: every few milliseconds at a microsecond a
// step) instead of once per step. finish() reports what is left, so the
// reported items sum to the items added.
class ProgressBatch {
 public:
  explicit ProgressBatch(const ProgressFn& progress, std::size_t batch = 4096)
      : progress_(progress), batch_(batch) {}

  // One step that finished `items` items.
  void add(std::size_t items = 1) {
    pending_ += items;
    step();
  }
  // One step that finished no item (a stale queue entry, a query that
  // oriented nothing): it brings the next call nearer, moving nothing.
  void step() {
    if (++steps_ >= batch_) finish();
  }
  void finish() {
    if (progress_ && (pending_ || steps_)) progress_(pending_);
    pending_ = 0;
    steps_ = 0;
  }

 private:
  const ProgressFn& progress_;
  std::size_t batch_;
  std::size_t pending_ = 0;
  std::size_t steps_ = 0;
};

// `less` for std::sort and its kin that calls `progress` with 0 items every
// 2^16 comparisons (a comparison takes nanoseconds; sorting 10^7 items makes
// about 2.3e8). The count lives with the caller, since sorts copy their
// comparator.
template <class Less>
auto checkedLess(const ProgressFn& progress, std::size_t& comparisons, Less less) {
  constexpr std::size_t comparisonsPerCall = std::size_t{1} << 16;
  return [&progress, &comparisons, less](const auto& a, const auto& b) {
    if (++comparisons % comparisonsPerCall == 0 && progress) progress(0);
    return less(a, b);
  };
}

// Large arrays made in slices of 2^18 elements, with a call of `progress`
// (0 items) after each: the first touch of hundreds of megabytes is serial
// and takes seconds where page faults are slow (a loaded virtual machine).
// resizeChecked grows `values` to `count` elements, each `value...` (none:
// value-initialized); appendChecked appends a copy of `from`.
template <class T, class... Value>
void resizeChecked(std::vector<T>& values, std::size_t count, const ProgressFn& progress, const Value&... value) {
  constexpr std::size_t slice = std::size_t{1} << 18;
  values.reserve(count);
  while (values.size() < count) {
    values.resize(std::min(count, values.size() + slice), value...);
    if (progress) progress(0);
  }
}
template <class T>
void appendChecked(std::vector<T>& values, std::span<const T> from, const ProgressFn& progress) {
  constexpr std::size_t slice = std::size_t{1} << 18;
  values.reserve(values.size() + from.size());
  for (std::size_t begin = 0; begin < from.size(); begin += slice) {
    const auto first = from.begin() + static_cast<std::ptrdiff_t>(begin);
    values.insert(values.end(), first, first + static_cast<std::ptrdiff_t>(std::min(slice, from.size() - begin)));
    if (progress) progress(0);
  }
}

// The listener of a phase whose items are not counted (see above): every
// call becomes a call with 0 items. Empty when `progress` is.
inline ProgressFn cancellationOnly(const ProgressFn& progress) {
  if (!progress) return {};
  return [&progress](std::size_t) { progress(0); };
}

}  // namespace pcflow
