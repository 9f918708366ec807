// Data-parallel loops over points (oneTBB). Included by .cpp files only, so
// that public headers do not pull in TBB.
#pragma once
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "pcflow/geometry/progress.hpp"

namespace pcflow {

// body(i) for i in [0, count), in parallel. Each i must write only its own
// outputs, which makes the result independent of the thread count.
template <class Body>
void parallelFor(std::size_t count, Body&& body, const ProgressFn& progress = {},
                 std::size_t grain = 512) {
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, count, grain),
                    [&](const tbb::blocked_range<std::size_t>& range) {
                      for (std::size_t i = range.begin(); i != range.end(); ++i) body(i);
                      if (progress) progress(range.size());
                    });
}

}  // namespace pcflow
