#include "support/run_pipeline.hpp"

#include <catch2/catch.hpp>

#include "support/test_nodes.hpp"

namespace pcflow::test {

RunResult runPipeline(const std::string& yaml, RunOptions options) {
  const Pipeline pipeline = loadPipelineText(yaml, testRegistry());
  Runtime runtime(testRegistry());
  options.useCache = false;
  RunResult result = runtime.run(pipeline, options);
  INFO(result.error());
  REQUIRE(result.ok());
  return result;
}

std::string runError(const std::string& yaml) {
  const Pipeline pipeline = loadPipelineText(yaml, testRegistry());
  Runtime runtime(testRegistry());
  return runtime.run(pipeline, {.useCache = false}).error();
}

}  // namespace pcflow::test
