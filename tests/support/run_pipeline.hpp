// Running a pipeline written inline, for node tests.
#pragma once
#include <string>

#include "pcflow/runtime/runtime.hpp"

namespace pcflow::test {

// Loads `yaml` with the test registry, runs it without caches, and
// requires success; returns the result with every output kept.
RunResult runPipeline(const std::string& yaml, RunOptions options = {});
// The same, returning the first error message ("" when it succeeded).
std::string runError(const std::string& yaml);

}  // namespace pcflow::test
