// Snapshot testing: record, check, mismatch -> .snap.new, review, accept,
// reject, CI=true writes nothing, the Catch2 matcher, and the fingerprints of
// values too large for a payload.
#include <catch2/catch.hpp>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <numeric>

#include "pcflow/graph/frames.hpp"
#include "pcflow/graph/neighbors.hpp"
#include "pcflow/graph/point_cloud.hpp"
#include "pcflow/nodes/builtin.hpp"
#include "pcflow/runtime/base64.hpp"
#include "pcflow/runtime/snapshot.hpp"
#include "pcflow/runtime/snapshot_matcher.hpp"
#include "support/cli.hpp"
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

TEST_CASE("snapshots: large values keep a fingerprint, checked with the stored tolerances", "[runtime][snapshot]") {
  std::vector<Vec3> positions;
  for (int i = 0; i < 1000; ++i) positions.emplace_back(i, (i * i) % 17, i % 5);
  const Value cloud = Value::of(PointCloud(positions));
  const nlohmann::json small = makeSnapshot(cloud, "x.points", 1 << 20);
  const nlohmann::json large = makeSnapshot(cloud, "x.points", 100);
  CHECK(small.contains("payload"));
  CHECK_FALSE(small.contains("fingerprint"));
  CHECK_FALSE(large.contains("payload"));
  CHECK(large.contains("fingerprint"));
  CHECK(compareWithSnapshot(large, cloud, test::testRegistry()).empty());

  positions[10].x() += 1e-3;  // 1e-6 x the diagonal: far beyond position 1e-9
  const Value moved = Value::of(PointCloud(positions));
  const auto differences = compareWithSnapshot(large, moved, test::testRegistry());
  REQUIRE_FALSE(differences.empty());
  CHECK_THAT(differences[0], Catch::Contains("positions: 1 of 1000 differ") && Catch::Contains("#10 "));

  nlohmann::json tolerant = large;
  tolerant["tolerance"]["position"] = 1e-5;  // a user loosened it in the file
  CHECK(compareWithSnapshot(tolerant, moved, test::testRegistry()).empty());

  nlohmann::json signFree = large;
  signFree["tolerance"]["sign_free_vectors"] = true;  // the fingerprint kept no sign-free sums
  const auto edited = compareWithSnapshot(signFree, moved, test::testRegistry());
  REQUIRE(edited.size() == 1);
  CHECK_THAT(edited[0], Catch::Contains("record the snapshot again"));
}

namespace {

// A type whose byteSize() is large and whose serialize() is counted: the
// payload decision must not serialize.
struct Opaque {};
struct OpaqueType final : TypeInfo {
  mutable int serialized = 0;
  std::string_view name() const override { return "Opaque"; }
  Digest digest(const void*) const override { return digestOf("opaque", 6); }
  void serialize(const void*, ByteWriter&) const override { ++serialized; }
  std::shared_ptr<const void> deserialize(ByteReader&) const override { return std::make_shared<Opaque>(); }
  nlohmann::json summary(const void*) const override { return {{"opaque", true}}; }
  CompareReport compare(const void*, const void*, const CompareTolerance&) const override { return {}; }
  std::size_t byteSize(const void*) const override { return std::size_t(1) << 40; }
};

}  // namespace

TEST_CASE("snapshots: too large for a payload is decided from byteSize(), without serializing",
          "[runtime][snapshot]") {
  const OpaqueType type;
  const Value value(type, std::make_shared<Opaque>());
  const nlohmann::json snapshot = makeSnapshot(value, "x.out", 256 * 1024);
  CHECK(type.serialized == 0);
  CHECK_FALSE(snapshot.contains("payload"));
  CHECK_FALSE(snapshot.contains("fingerprint"));  // no fingerprint for this type: its summary is compared
}

namespace {

constexpr std::size_t kLargePoints = 20000;  // 20,000 x 56 bytes: over the 256 KiB payload limit

// `values` stored as a column of `type`.
ColumnValues inType(ColumnType type, const std::vector<double>& values) {
  ColumnValues typed(type, values.size());
  for (std::size_t i = 0; i < values.size(); ++i) typed.set(i, values[i]);
  return typed;
}

// A cloud over the payload limit, with a `dmin` column between 0.75 and 1.25
// and unit normals; with an `origin` column when `origins`.
PointCloud largeCloud(bool origins = false) {
  std::vector<Vec3> positions, normals;
  std::vector<double> dmin, origin;
  for (std::size_t i = 0; i < kLargePoints; ++i) {
    const double t = 0.001 * static_cast<double>(i);
    positions.emplace_back(std::cos(t) * (2 + std::cos(7 * t)), std::sin(t) * (2 + std::cos(7 * t)), std::sin(7 * t));
    normals.push_back(Vec3(std::cos(3 * t), std::sin(3 * t), 0.5).normalized());
    dmin.push_back(1 + 0.25 * std::sin(0.37 * static_cast<double>(i)));
    origin.push_back(static_cast<double>(3 * i + 1));
  }
  PointCloud cloud = PointCloud(std::move(positions))
                         .with(Column::vectors("normal", std::move(normals)))
                         .with(Column::scalars("dmin", std::move(dmin)));
  return origins ? cloud.with(Column::fromValues("origin", 1, inType(ColumnType::i32, origin))) : cloud;
}

std::vector<std::size_t> sampledRows(const nlohmann::json& snapshot) {
  const std::string bytes = base64Decode(snapshot.at("fingerprint").at("sample").at("rows").get<std::string>());
  ByteReader reader(bytes);
  const auto rows = reader.array<std::uint64_t>();
  return {rows.begin(), rows.end()};
}

// The first row at or after `from` that is (or is not) sampled, with a dmin
// well inside its range (not a minimum or maximum the summary would see).
std::size_t rowAfter(std::size_t from, const std::vector<std::size_t>& sampled, bool inSample, const PointCloud& cloud) {
  for (std::size_t row = from;; ++row) {
    const bool isSampled = std::binary_search(sampled.begin(), sampled.end(), row);
    if (isSampled == inSample && std::abs(cloud.column("dmin").at(row) - 1) < 0.1) return row;
  }
}

// `cloud` with column `name` replaced by `change` applied to a copy of its values.
PointCloud withColumnChanged(const PointCloud& cloud, const std::string& name,
                             const std::function<void(std::vector<double>&)>& change) {
  const Column& column = cloud.column(name);
  std::vector<double> values;
  for (std::size_t row = 0; row < column.rows(); ++row)
    for (int c = 0; c < column.width(); ++c) values.push_back(column.at(row, c));
  change(values);
  return cloud.with(Column::fromValues(name, column.width(), inType(column.type(), values)));
}

std::vector<Vec3> normalsOf(const PointCloud& cloud) {
  const Column& normal = cloud.column("normal");
  std::vector<Vec3> normals;
  for (std::size_t row = 0; row < normal.rows(); ++row) normals.emplace_back(normal.at(row, 0), normal.at(row, 1), normal.at(row, 2));
  return normals;
}

std::vector<std::string> check(const nlohmann::json& snapshot, const PointCloud& cloud) {
  return compareWithSnapshot(snapshot, Value::of(cloud), test::testRegistry());
}

}  // namespace

TEST_CASE("snapshots of clouds over the payload limit see a change at one point", "[runtime][snapshot]") {
  const PointCloud cloud = largeCloud();
  REQUIRE(Value::of(cloud).byteSize() > SnapshotOptions{}.payloadLimit);
  const nlohmann::json snapshot = makeSnapshot(Value::of(cloud), "x.points", SnapshotOptions{}.payloadLimit);
  REQUIRE_FALSE(snapshot.contains("payload"));
  REQUIRE(snapshot.contains("fingerprint"));
  CHECK(snapshot.dump().size() < 2 * SnapshotOptions{}.payloadLimit);
  CHECK(check(snapshot, cloud).empty());
  const auto sampled = sampledRows(snapshot);
  CHECK(sampled.size() >= 1024);
  CHECK(sampled.size() < kLargePoints / 4);

  for (const bool inSample : {false, true}) {
    const std::size_t a = rowAfter(101, sampled, inSample, cloud), b = rowAfter(a + 50, sampled, inSample, cloud);
    INFO((inSample ? "sampled rows " : "rows outside the sample ") << a << " and " << b);

    SECTION(std::string("two points' dmin swapped: ") + (inSample ? "sampled" : "not sampled")) {
      const auto differences = check(snapshot, withColumnChanged(cloud, "dmin", [&](auto& v) { std::swap(v[a], v[b]); }));
      REQUIRE_FALSE(differences.empty());
      CHECK_THAT(differences[0], Catch::Contains("dmin"));
      if (inSample) CHECK_THAT(differences[0], Catch::Contains("#" + std::to_string(a)));
    }
    SECTION(std::string("two points' positions swapped: ") + (inSample ? "sampled" : "not sampled")) {
      std::vector<Vec3> positions(cloud.positions().begin(), cloud.positions().end());
      std::swap(positions[a], positions[b]);
      const auto differences = check(snapshot, cloud.withPositions(std::move(positions)));
      REQUIRE_FALSE(differences.empty());
      CHECK_THAT(differences[0], Catch::Contains("positions"));
    }
    SECTION(std::string("one point's dmin off by 1e-5: ") + (inSample ? "sampled" : "not sampled")) {
      // the mean moves by 5e-10 of itself: within the summary's relative 1e-9
      const auto differences = check(snapshot, withColumnChanged(cloud, "dmin", [&](auto& v) { v[a] *= 1 + 1e-5; }));
      REQUIRE_FALSE(differences.empty());
      CHECK_THAT(differences[0], Catch::Contains("column 'dmin'"));
    }
    SECTION(std::string("one point's normal turned by 0.01 degree: ") + (inSample ? "sampled" : "not sampled")) {
      std::vector<Vec3> normals = normalsOf(cloud);
      normals[a] = Eigen::AngleAxisd(0.01 * 3.14159265358979 / 180, Vec3::UnitZ()) * normals[a];
      const auto differences = check(snapshot, cloud.with(Column::vectors("normal", std::move(normals))));
      REQUIRE_FALSE(differences.empty());
      CHECK_THAT(differences[0], Catch::Contains("column 'normal'"));
    }
  }
  SECTION("an integer changed at one point") {
    const PointCloud labelled = cloud.with(Column::fromValues("label", 1, inType(ColumnType::i32, std::vector<double>(kLargePoints, 3))));
    const nlohmann::json recorded = makeSnapshot(Value::of(labelled), "x.points", SnapshotOptions{}.payloadLimit);
    const std::size_t a = rowAfter(7, sampledRows(recorded), false, labelled);
    const auto differences = check(recorded, withColumnChanged(labelled, "label", [&](auto& v) { v[a] = 4; }));
    REQUIRE(differences.size() == 1);
    CHECK_THAT(differences[0], Catch::Contains("column 'label': its exact values differ"));
  }
  SECTION("a value that became NaN") {
    const std::size_t a = rowAfter(7, sampled, false, cloud);
    const auto differences =
        check(snapshot, withColumnChanged(cloud, "dmin", [&](auto& v) { v[a] = std::numeric_limits<double>::quiet_NaN(); }));
    REQUIRE_FALSE(differences.empty());
    CHECK_THAT(differences[0], Catch::Contains("column 'dmin': its non-finite values"));
  }
}

TEST_CASE("snapshots of clouds over the payload limit pass changes within the tolerances", "[runtime][snapshot]") {
  const CompareTolerance tolerance;
  for (const bool origins : {false, true}) {
    INFO((origins ? "matched by origin" : "matched by index"));
    const PointCloud cloud = largeCloud(origins);
    const nlohmann::json snapshot = makeSnapshot(Value::of(cloud), "x.points", SnapshotOptions{}.payloadLimit);
    REQUIRE(snapshot.at("fingerprint").at("keys") == (origins ? "origin" : "index"));
    const double diagonal = snapshot.at("fingerprint").at("channels").at(0).at("scale").get<double>();

    // Every value moved by almost its whole tolerance, all the same way (the
    // worst case for sums) or with alternating signs; no value is near a
    // boundary that could flip, since nothing is rounded.
    for (const double sign : {1.0, -1.0}) {
      std::vector<Vec3> positions(cloud.positions().begin(), cloud.positions().end());
      std::vector<Vec3> normals = normalsOf(cloud);
      for (std::size_t i = 0; i < positions.size(); ++i) {
        const double s = sign > 0 ? 1.0 : (i % 2 ? 1.0 : -1.0);
        positions[i] += s * 0.99 * tolerance.position * diagonal * Vec3(1, 1, 1).normalized();
        normals[i] = Eigen::AngleAxisd(s * 0.99 * tolerance.angleDegrees * 3.14159265358979 / 180, Vec3::UnitZ()) * normals[i];
      }
      const PointCloud noisy = withColumnChanged(cloud, "dmin", [&](auto& v) {
                                 for (std::size_t i = 0; i < v.size(); ++i)
                                   v[i] *= 1 + (sign > 0 || i % 2 ? 0.99 : -0.99) * tolerance.relative;
                               })
                                   .withPositions(std::move(positions))
                                   .with(Column::vectors("normal", std::move(normals)));
      REQUIRE(compareValues(cloud, noisy, tolerance).equal);  // what a full payload would say
      const auto differences = check(snapshot, noisy);
      CHECK(differences.empty());
      for (const auto& line : differences) UNSCOPED_INFO(line);
    }
    if (origins) {
      // matched by origin: the same points in another order match
      std::vector<std::size_t> order(cloud.size());
      std::iota(order.begin(), order.end(), std::size_t{0});
      std::reverse(order.begin(), order.end());
      std::vector<Vec3> positions;
      for (std::size_t i : order) positions.push_back(cloud.positions()[i]);
      PointCloud reversed(std::move(positions));
      for (const Column& column : cloud.columns()) {
        std::vector<double> values;
        for (std::size_t i : order)
          for (int c = 0; c < column.width(); ++c) values.push_back(column.at(i, c));
        reversed = reversed.with(Column::fromValues(column.name(), column.width(), inType(column.type(), values)));
      }
      REQUIRE(compareValues(cloud, reversed, tolerance).equal);
      CHECK(check(snapshot, reversed).empty());
    }
  }
}

TEST_CASE("snapshots of frames and neighbor lists over the payload limit see a change at one row", "[runtime][snapshot]") {
  const PointCloud cloud = largeCloud();
  const std::vector<Vec3> normals = normalsOf(cloud);
  Frames frames;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const Vec3 normal = normals[i];
    const Vec3 tangent = normal.unitOrthogonal();
    frames.centroid.push_back(cloud.positions()[i]);
    frames.normal.push_back(normal);
    frames.tangent.push_back(tangent);
    frames.bitangent.push_back(normal.cross(tangent));
    frames.eigenvalues.emplace_back(1e-4 * cloud.column("dmin").at(i), 0.5, 1.0);
    frames.status.push_back(static_cast<std::uint8_t>(i % 7 == 0));
  }
  const nlohmann::json snapshot = makeSnapshot(Value::of(frames), "pca.frames", SnapshotOptions{}.payloadLimit);
  REQUIRE(snapshot.contains("fingerprint"));
  const auto sampled = sampledRows(snapshot);
  const std::size_t a = rowAfter(11, sampled, false, cloud), b = rowAfter(a + 40, sampled, false, cloud);
  auto checkFrames = [&](const Frames& changed) {
    return compareWithSnapshot(snapshot, Value::of(changed), test::testRegistry());
  };
  CHECK(checkFrames(frames).empty());
  Frames swapped = frames;
  std::swap(swapped.normal[a], swapped.normal[b]);
  CHECK_FALSE(checkFrames(swapped).empty());
  Frames smaller = frames;
  smaller.eigenvalues[a].x() *= 1 + 1e-5;
  CHECK_FALSE(checkFrames(smaller).empty());
  Frames status = frames;
  status.status[a] = 2;
  CHECK_FALSE(checkFrames(status).empty());
  Frames noisy = frames;
  for (auto& eigenvalues : noisy.eigenvalues) eigenvalues *= 1 + 0.5e-9;
  CHECK(checkFrames(noisy).empty());

  Neighbors neighbors;
  neighbors.offsets.push_back(0);
  for (std::size_t i = 0; i < kLargePoints; ++i) {
    for (std::size_t k = 1; k <= 4; ++k) neighbors.indices.push_back(static_cast<Index>((i + k) % kLargePoints));
    neighbors.offsets.push_back(neighbors.indices.size());
  }
  const nlohmann::json lists = makeSnapshot(Value::of(neighbors), "knn.neighbors", SnapshotOptions{}.payloadLimit);
  REQUIRE(lists.contains("fingerprint"));
  auto checkLists = [&](const Neighbors& changed) {
    return compareWithSnapshot(lists, Value::of(changed), test::testRegistry());
  };
  CHECK(checkLists(neighbors).empty());
  Neighbors other = neighbors;
  other.indices[4 * a + 2] = static_cast<Index>(b);
  CHECK_FALSE(checkLists(other).empty());
}

namespace {

// The demo pipeline's cloud at 6,000 points (over the payload limit), as
// `pcflow snapshot check pipelines/demo.yaml --set n=6000` computes it.
const std::string kDemoPipeline = std::string(PCFLOW_SOURCE_DIR) + "/pipelines/demo.yaml";

Value demoCloud() {
  Registry registry;
  registerBuiltinNodes(registry);
  const Pipeline pipeline = loadPipelineFile(kDemoPipeline, registry, {.overrides = {"n=6000"}});
  Runtime runtime(registry);
  RunOptions options;
  options.runSinks = false;
  const RunResult result = runtime.run(pipeline, options);
  REQUIRE(result.ok());
  return result.output("pca", "points");
}

nlohmann::json readJsonFile(const std::filesystem::path& file) {
  std::ifstream in(file);
  return nlohmann::json::parse(in);
}

}  // namespace

TEST_CASE("snapshots: the matcher and `pcflow snapshot check` agree, with the stored tolerances",
          "[runtime][snapshot][cli]") {
  ::unsetenv("CI");
  test::TempDir dir;
  const Value value = demoCloud();
  const PointCloud& cloud = value.as<PointCloud>();
  REQUIRE(value.byteSize() > SnapshotOptions{}.payloadLimit);
  const auto file = dir / "demo/save.points.snap.json";
  const auto pending = dir / "demo/save.points.snap.new";
  CompareTolerance tolerance;
  tolerance.relative = 3e-9;  // as if edited in the file: both paths must keep it
  tolerance.position = 2e-9;

  struct Variant {
    const char* what;
    std::function<void(std::vector<double>&)> change;
    bool matches;
  };
  const std::vector<Variant> variants = {
      {"surface_variation swapped between two points", [](auto& v) { std::swap(v[1234], v[4321]); }, false},
      {"surface_variation off by 1e-6 at one point", [](auto& v) { v[2345] *= 1 + 1e-6; }, false},
      {"surface_variation within tolerance everywhere", [&](auto& v) { for (double& x : v) x *= 1 + 2.5e-9; }, true},
  };
  for (const auto& variant : variants) {
    INFO(variant.what);
    // the snapshot is recorded from the changed cloud, and the pipeline's own is checked against it
    const PointCloud recorded = withColumnChanged(cloud, "surface_variation", variant.change);
    std::filesystem::create_directories(file.parent_path());
    {
      std::ofstream out(file);
      out << makeSnapshot(Value::of(recorded), "pca.points", SnapshotOptions{}.payloadLimit, tolerance).dump(2);
    }
    REQUIRE(readJsonFile(file).contains("fingerprint"));

    const auto cli = test::runCli({"snapshot", "check", kDemoPipeline, "--dir", dir.path().string(), "--set", "n=6000"});
    CHECK_THAT(cli.out, Catch::Contains((variant.matches ? "ok       save.points" : "MISMATCH save.points")));
    CHECK(std::filesystem::exists(pending) == !variant.matches);
    if (!variant.matches) CHECK(readJsonFile(pending).at("tolerance") == readJsonFile(file).at("tolerance"));
    std::filesystem::remove(pending);

    MatchesSnapshot matcher(file);
    CHECK(matcher.match(value) == variant.matches);
    CHECK(std::filesystem::exists(pending) == !variant.matches);
    if (!variant.matches) {
      CHECK_THAT(matcher.describe(), Catch::Contains("surface_variation"));
      const nlohmann::json proposed = readJsonFile(pending);
      CHECK(proposed.at("tolerance") == readJsonFile(file).at("tolerance"));
      CHECK(proposed.at("source") == "pca.points");
      CHECK(compareWithSnapshot(proposed, value, test::testRegistry()).empty());
    }
    std::filesystem::remove(pending);
  }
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
