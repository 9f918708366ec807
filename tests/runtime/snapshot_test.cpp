// Snapshot testing: record, check, mismatch -> .snap.new, review, accept,
// reject, CI=true writes nothing, and the Catch2 matcher.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <fstream>

#include "pcflow/graph/point_cloud.hpp"
#include "pcflow/runtime/snapshot.hpp"
#include "pcflow/runtime/snapshot_matcher.hpp"
#include "support/test_nodes.hpp"

using namespace pcflow;

namespace {

Pipeline linePipeline(double value, const std::filesystem::path& out) {
  return loadPipelineText("pcflow: 1\nname: line\nnodes:\n  line: { type: Line, params: { value: " + std::to_string(value) +
                              ", n: 30 } }\n  save: { type: WritePoints, in: { points: line }, params: { path: " +
                              out.string() + " } }\n",
                          test::testRegistry());
}

RunResult runWithoutSinks(const Pipeline& pipeline) {
  Runtime runtime(test::testRegistry());
  RunOptions options;
  options.runSinks = false;
  return runtime.run(pipeline, options);
}

// CI=true for the scope of a test section.
struct CiScope {
  CiScope() { ::setenv("CI", "true", 1); }
  ~CiScope() { ::unsetenv("CI"); }
};

}  // namespace

TEST_CASE("snapshots: record, then check matches, sinks are observed, not run", "[runtime][snapshot]") {
  ::unsetenv("CI");
  test::TempDir dir;
  const Pipeline pipeline = linePipeline(1, dir / "never.ply");
  const SnapshotOptions options{.dir = dir.path()};
  const RunResult result = runWithoutSinks(pipeline);
  REQUIRE(result.ok());
  CHECK(result.record("save").outcome == NodeOutcome::notRun);
  const auto recorded = recordSnapshots(pipeline, result, options);
  REQUIRE(recorded.size() == 1);
  CHECK(recorded[0].file == dir / "line" / "save.points.snap.json");
  CHECK_FALSE(std::filesystem::exists(dir / "never.ply"));

  const auto verdicts = checkSnapshots(pipeline, runWithoutSinks(pipeline), test::testRegistry(), options);
  REQUIRE(verdicts.size() == 1);
  CHECK(verdicts[0].status == SnapshotStatus::matched);
  CHECK(pendingSnapshots(dir.path()).empty());

  SECTION("a changed value is a mismatch naming the worst offenders, with a .snap.new to review") {
    const Pipeline changed = linePipeline(1.5, dir / "never.ply");
    const auto mismatch = checkSnapshots(changed, runWithoutSinks(changed), test::testRegistry(), options);
    REQUIRE(mismatch.size() == 1);
    CHECK(mismatch[0].status == SnapshotStatus::mismatched);
    REQUIRE_FALSE(mismatch[0].differences.empty());
    CHECK_THAT(mismatch[0].differences[0], Catch::Contains("positions: 30 of 30 differ"));
    CHECK_THAT(mismatch[0].differences[0], Catch::Contains("#"));
    const auto pending = pendingSnapshots(dir.path());
    REQUIRE(pending.size() == 1);

    SECTION("accept makes it the snapshot") {
      acceptSnapshot(pending[0]);
      CHECK(pendingSnapshots(dir.path()).empty());
      CHECK(checkSnapshots(changed, runWithoutSinks(changed), test::testRegistry(), options)[0].status ==
            SnapshotStatus::matched);
    }
    SECTION("reject keeps the old one") {
      rejectSnapshot(pending[0]);
      CHECK(pendingSnapshots(dir.path()).empty());
      CHECK(checkSnapshots(pipeline, runWithoutSinks(pipeline), test::testRegistry(), options)[0].status ==
            SnapshotStatus::matched);
    }
  }
  SECTION("under CI=true a mismatch writes nothing, and record refuses") {
    CiScope ci;
    const Pipeline changed = linePipeline(2, dir / "never.ply");
    const auto mismatch = checkSnapshots(changed, runWithoutSinks(changed), test::testRegistry(), options);
    CHECK(mismatch[0].status == SnapshotStatus::mismatched);
    CHECK(mismatch[0].pending.empty());
    CHECK(pendingSnapshots(dir.path()).empty());
    CHECK_THROWS_WITH(recordSnapshots(changed, runWithoutSinks(changed), options), Catch::Contains("CI=true"));
  }
}

TEST_CASE("snapshots: a missing snapshot fails and proposes one", "[runtime][snapshot]") {
  ::unsetenv("CI");
  test::TempDir dir;
  const Pipeline pipeline = linePipeline(1, dir / "never.ply");
  const auto verdicts = checkSnapshots(pipeline, runWithoutSinks(pipeline), test::testRegistry(), {.dir = dir.path()});
  REQUIRE(verdicts.size() == 1);
  CHECK(verdicts[0].status == SnapshotStatus::missing);
  CHECK(std::filesystem::exists(verdicts[0].pending));
}

TEST_CASE("snapshots: large values keep only their summary, compared within tolerance", "[runtime][snapshot]") {
  std::vector<Vec3> positions;
  for (int i = 0; i < 1000; ++i) positions.emplace_back(i, (i * i) % 17, i % 5);  // well spread: no zero eigenvalue
  const Value cloud = Value::of(PointCloud(positions));
  const nlohmann::json small = makeSnapshot(cloud, "x.points", 1 << 20);
  const nlohmann::json summaryOnly = makeSnapshot(cloud, "x.points", 100);
  CHECK(small.contains("payload"));
  CHECK_FALSE(summaryOnly.contains("payload"));
  CHECK(compareWithSnapshot(summaryOnly, cloud, test::testRegistry()).empty());

  positions[10].x() += 1e-3;  // moves the centroid by 1e-6: far beyond relative 1e-9
  const Value moved = Value::of(PointCloud(positions));
  const auto differences = compareWithSnapshot(summaryOnly, moved, test::testRegistry());
  REQUIRE_FALSE(differences.empty());
  CHECK_THAT(differences[0], Catch::Contains("summary .centroid[0]"));

  nlohmann::json tolerant = summaryOnly;
  tolerant["tolerance"]["relative"] = 1e-3;  // a user loosened it in the file
  CHECK(compareWithSnapshot(tolerant, moved, test::testRegistry()).empty());
}

TEST_CASE("snapshots: the Catch2 matcher", "[runtime][snapshot]") {
  ::unsetenv("CI");
  test::TempDir dir;
  const Value cloud = Value::of(PointCloud(std::vector<Vec3>{{1, 2, 3}, {4, 5, 6}}));
  const auto file = dir / "cloud.snap.json";
  {
    std::ofstream out(file);
    out << makeSnapshot(cloud, "test", 1 << 20).dump(2);
  }
  CHECK_THAT(cloud, MatchesSnapshot(file));

  const Value other = Value::of(PointCloud(std::vector<Vec3>{{1, 2, 3}, {4, 5, 7}}));
  MatchesSnapshot matcher(file);
  CHECK_FALSE(matcher.match(other));
  CHECK_THAT(matcher.describe(), Catch::Contains("positions: 1 of 2 differ"));
  CHECK(std::filesystem::exists(dir / "cloud.snap.new"));
}
