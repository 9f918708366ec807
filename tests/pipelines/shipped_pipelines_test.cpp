// Every pipeline shipped in pipelines/ is snapshot-checked: it loads, runs,
// and what its sinks receive matches tests/snapshots/<pipeline>/ within the
// recorded tolerances. Pipelines with a `data` parameter read
// ../shared/data and skip when it is absent; so do those run on a scan from
// there (`input` set to a file of ../shared/data), whose snapshots of other
// scans than the default's are kept in tests/snapshots/<scan>/<pipeline>/.
#include <catch2/catch.hpp>

#include <fstream>
#include <sstream>

#include "pcflow/nodes/builtin.hpp"
#include "pcflow/runtime/snapshot.hpp"
#include "support/data.hpp"

using namespace pcflow;

namespace {

std::vector<std::filesystem::path> shippedPipelines() {
  std::vector<std::filesystem::path> files;
  for (const auto& item : std::filesystem::directory_iterator(std::filesystem::path(PCFLOW_SOURCE_DIR) / "pipelines"))
    if (item.path().extension() == ".yaml") files.push_back(item.path());
  std::sort(files.begin(), files.end());
  return files;
}

// `scan`: a file of ../shared/data given as the pipeline's `input`;
// `snapshotFolder`: below tests/snapshots, where this run's snapshots are.
void checkShipped(const std::string& stem, const std::string& scan = "", const std::string& snapshotFolder = "",
                  std::vector<std::string> overrides = {}) {
  Registry registry;
  registerBuiltinNodes(registry);
  const auto file = std::filesystem::path(PCFLOW_SOURCE_DIR) / "pipelines" / (stem + ".yaml");
  const std::string text = [&] { std::ifstream in(file); std::stringstream s; s << in.rdbuf(); return s.str(); }();
  if (text.find("${data}") != std::string::npos || !scan.empty()) {
    PCFLOW_REQUIRE_DATA(data);
    overrides.push_back(scan.empty() ? "data=" + data.string() : "input=" + (data / scan).string());
  }
  const Pipeline pipeline = loadPipelineFile(file, registry, {.overrides = overrides});
  Runtime runtime(registry);
  RunOptions options;
  options.runSinks = false;
  const RunResult result = runtime.run(pipeline, options);
  INFO(result.error());
  REQUIRE(result.ok());
  SnapshotOptions snapshots;
  snapshots.dir = std::filesystem::path(PCFLOW_SOURCE_DIR) / "tests/snapshots" / snapshotFolder;
  const auto verdicts = checkSnapshots(pipeline, result, registry, snapshots);
  CHECK_FALSE(verdicts.empty());
  for (const auto& verdict : verdicts) {
    INFO(stem << ": " << verdict.name);
    for (const auto& line : verdict.differences) UNSCOPED_INFO(line);
    CHECK(verdict.status == SnapshotStatus::matched);
  }
}

}  // namespace

TEST_CASE("every shipped pipeline has a snapshot test below", "[pipelines]") {
  std::vector<std::string> stems;
  for (const auto& file : shippedPipelines()) stems.push_back(file.stem().string());
  CHECK(stems == std::vector<std::string>{"ball-pivot", "bunny-curvature", "bunny-normals", "curvature-benchmark",
                                          "demo", "denoise", "fill-holes", "fill-mesh-holes", "normals",
                                          "orient-scale-space", "scale-space-mesh", "scan-to-surface"});
}

TEST_CASE("pipeline demo matches its snapshots", "[pipelines]") { checkShipped("demo"); }

TEST_CASE("pipeline ball-pivot matches its snapshots", "[pipelines]") { checkShipped("ball-pivot"); }

TEST_CASE("pipeline scale-space-mesh matches its snapshots", "[pipelines]") { checkShipped("scale-space-mesh"); }

TEST_CASE("pipeline scale-space-mesh matches its snapshots on bun000", "[pipelines]") {
  checkShipped("scale-space-mesh", "bun000.ply", "scale-space-mesh-variants/bun000");
}

TEST_CASE("pipeline fill-holes matches its snapshots", "[pipelines]") { checkShipped("fill-holes"); }

TEST_CASE("pipeline fill-holes matches its snapshots on bun000", "[pipelines]") {
  checkShipped("fill-holes", "bun000.ply", "fill-holes-variants/bun000");
}

TEST_CASE("pipeline fill-mesh-holes matches its snapshots", "[pipelines]") { checkShipped("fill-mesh-holes"); }

TEST_CASE("pipeline fill-mesh-holes matches its snapshots on bun_zipper_res3", "[pipelines]") {
  checkShipped("fill-mesh-holes", "bun_zipper_res3.ply", "fill-mesh-holes-variants/bun_zipper_res3");
}

TEST_CASE("pipeline scan-to-surface matches its snapshots", "[pipelines]") { checkShipped("scan-to-surface"); }

TEST_CASE("pipeline scan-to-surface matches its snapshots on bun000", "[pipelines]") {
  checkShipped("scan-to-surface", "bun000.ply", "scan-to-surface-variants/bun000");
}

TEST_CASE("pipeline bunny-normals matches its snapshots", "[pipelines]") { checkShipped("bunny-normals"); }

TEST_CASE("pipeline bunny-curvature matches its snapshots", "[pipelines]") { checkShipped("bunny-curvature"); }

TEST_CASE("pipeline curvature-benchmark matches its snapshots", "[pipelines]") { checkShipped("curvature-benchmark"); }

TEST_CASE("pipeline normals matches its snapshots", "[pipelines]") { checkShipped("normals"); }

TEST_CASE("pipeline orient-scale-space matches its snapshots", "[pipelines]") { checkShipped("orient-scale-space"); }

TEST_CASE("pipeline denoise matches its snapshots on bun000", "[pipelines]") { checkShipped("denoise", "bun000.ply"); }

TEST_CASE("pipeline denoise matches its snapshots on room_scan1", "[pipelines]") {
  checkShipped("denoise", "room_scan1.pcd", "denoise-variants/room_scan1");
}

TEST_CASE("pipeline denoise matches its snapshots with method fleishman and mls", "[pipelines]") {
  checkShipped("denoise", "bun000.ply", "denoise-variants/fleishman", {"method=fleishman"});
  checkShipped("denoise", "bun000.ply", "denoise-variants/mls", {"method=mls"});
}
