// Node types for runtime tests: each counts how often it ran, so a test can
// tell a cache hit from a recomputation.
#pragma once
#include <filesystem>
#include <string>

#include "pcflow/graph/registry.hpp"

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

// A fresh, empty folder under the system temp dir, removed at destruction.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

 private:
  std::filesystem::path path_;
};

}  // namespace pcflow::test
