// Node types for runtime tests: each counts how often it ran, so a test can
// tell a cache hit from a recomputation.
#pragma once
#include <filesystem>
#include <string>

#include "pcflow/graph/registry.hpp"
#include "support/files.hpp"

namespace pcflow::test {

// Built-in nodes plus:
//   Line      source: `n` points (value, i, 0)                 params value, n
//   Offset    points -> points, x += dx                        param dx
//   Clamp     points -> points, x = min(x, max)                param max
//   Merge     two clouds -> their concatenation                inputs a, b
//   Slow      points -> points after `seconds`, cancellable    param seconds
//   Fail      points -> throws "boom"
//   Noise     nondeterministic source of `n` points
//   Meet      points -> points; two Meet nodes wait (up to 10 s) for each
//             other, so they finish only if they run at the same time
const Registry& testRegistry();

int executions(const std::string& type);  // runs of that type since resetExecutions()
void resetExecutions();

}  // namespace pcflow::test
