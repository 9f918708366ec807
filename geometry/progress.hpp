// How long loops in geometry/ report progress without knowing who listens.
#pragma once
#include <cstddef>
#include <functional>

namespace pcflow {

// Called from any thread with the number of items just finished (not a
// running total). It may throw to cancel: the exception leaves the loop and
// reaches the caller of the algorithm.
using ProgressFn = std::function<void(std::size_t itemsDone)>;

}  // namespace pcflow
