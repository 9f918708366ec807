// RunOptions::buildUnwired: outputs that nothing reads are not built, and a
// cache entry without them never serves a run that wants them.
#include <catch2/catch.hpp>

#include "pcflow/graph/frames.hpp"
#include "pcflow/graph/point_cloud.hpp"
#include "pcflow/runtime/runtime.hpp"
#include "support/test_nodes.hpp"

using namespace pcflow;

namespace {

const char* kNormals = R"(pcflow: 1
nodes:
  s: { type: Sample, params: { shape: sphere, n: 2000, seed: 1 } }
  knn: { type: KNN, in: { points: s }, params: { k: 10 } }
  pca: { type: PCAFrame, in: { points: s, neighbors: knn } }
)";

RunOptions onlyWired() {
  RunOptions options;
  options.buildUnwired = [](const std::string&, const PortSpec&) { return false; };
  return options;
}

}  // namespace

TEST_CASE("an output nothing reads is not built when the run says so", "[runtime][unwired]") {
  const Pipeline pipeline = loadPipelineText(kNormals, test::testRegistry());
  Runtime runtime(test::testRegistry());
  const RunResult lean = runtime.run(pipeline, onlyWired());
  REQUIRE(lean.ok());
  CHECK(lean.hasOutput("pca", "points"));
  CHECK_FALSE(lean.hasOutput("pca", "frames"));  // PCAFrame skipped its 96 bytes a point of frames
  CHECK(lean.output("pca", "points").as<PointCloud>().has("normal"));

  // the memory cache holds pca without frames: a run that wants them must not be served from it
  const RunResult full = runtime.run(pipeline);
  REQUIRE(full.ok());
  CHECK(full.record("pca").outcome == NodeOutcome::computed);
  REQUIRE(full.hasOutput("pca", "frames"));
  CHECK(full.output("pca", "frames").as<Frames>().normal.size() == 2000);
  // the same normals either way
  CHECK(full.output("pca", "points").digest() == lean.output("pca", "points").digest());

  // the entry with frames serves the lean run too
  CHECK(runtime.run(pipeline, onlyWired()).record("pca").outcome == NodeOutcome::memoryHit);
}
