// The disk store's cost: a hit reads an entry's header only, a value is
// read when a node that runs (or the run's result) needs it, and a payload
// found damaged then is a miss that the producer recomputes.
#include <catch2/catch.hpp>

#include <sys/stat.h>

#include <atomic>
#include <fstream>

#include "pcflow/graph/point_cloud.hpp"
#include "pcflow/nodes/builtin.hpp"
#include "pcflow/runtime/disk_cache.hpp"
#include "pcflow/runtime/runtime.hpp"
#include "support/files.hpp"

namespace pcflow {

// A test value whose deserialisations are counted.
struct Tally {
  std::int64_t value = 0;
};

namespace {
std::atomic<int> tallyReads{0};
}  // namespace

Digest digestValue(const Tally& tally) { return Hasher().u64(static_cast<std::uint64_t>(tally.value)).finish(); }
void serializeValue(const Tally& tally, ByteWriter& out) { out.put(tally.value); }
std::shared_ptr<const void> deserializeValue(TypeTag<Tally>, ByteReader& in) {
  ++tallyReads;
  return std::make_shared<const Tally>(Tally{in.get<std::int64_t>()});
}
nlohmann::json summarizeValue(const Tally& tally) { return tally.value; }
CompareReport compareValues(const Tally& expected, const Tally& actual, const CompareTolerance&) {
  CompareReport report;
  if (expected.value != actual.value) report.fail("the tallies differ");
  return report;
}
std::size_t byteSizeOf(const Tally&) { return sizeof(Tally); }

template <>
const TypeInfo& typeOf<Tally>() {
  static const TypeInfoFor<Tally> info("Tally");
  return info;
}

}  // namespace pcflow

using namespace pcflow;

namespace {

// Start (source of `value`) -> Add (x + `by`) nodes, on Tally values.
const Registry& tallyRegistry() {
  static const Registry types = [] {
    Registry built;
    registerBuiltinNodes(built);
    built.addValueType(typeOf<Tally>());
    built.add(NodeSpec("Start", "test: a tally").output("tally", typeOf<Tally>()).param(Param::integer("value").def(0)),
              [](NodeContext& context) { context.set("tally", Tally{context.integer("value")}); });
    built.add(NodeSpec("Add", "test: tally + by")
                  .input("tally", typeOf<Tally>())
                  .output("tally", typeOf<Tally>())
                  .param(Param::integer("by").def(1)),
              [](NodeContext& context) {
                context.set("tally", Tally{context.in<Tally>("tally").value + context.integer("by")});
              });
    return built;
  }();
  return types;
}

Pipeline tallies(std::int64_t lastBy = 1) {
  return loadPipelineText("pcflow: 1\nnodes:\n"
                          "  start: { type: Start, params: { value: 5 } }\n"
                          "  one: { type: Add, in: { tally: start } }\n"
                          "  two: { type: Add, in: { tally: one }, params: { by: " +
                              std::to_string(lastBy) + " } }\n",
                          tallyRegistry());
}

RunOptions keepNothing() {
  RunOptions options;
  // generic, so it reads as the keep() of any version of RunOptions
  options.keep = [](const std::string&, const std::string&, const auto&) { return false; };
  return options;
}

}  // namespace

TEST_CASE("store: a fully cached rerun reads no payload", "[runtime][store]") {
  test::TempDir cache;
  {
    Runtime runtime(tallyRegistry(), {.cacheDir = cache.path()});
    REQUIRE(runtime.run(tallies(), keepNothing()).ok());
  }
  tallyReads = 0;
  Runtime fresh(tallyRegistry(), {.cacheDir = cache.path()});
  const RunResult result = fresh.run(tallies(), keepNothing());
  REQUIRE(result.ok());
  for (const auto& record : result.records()) {
    CHECK(record.outcome == NodeOutcome::diskHit);
    CHECK(record.bytes == sizeof(Tally));  // --explain's bytes, from the header
  }
  CHECK(tallyReads == 0);

  // a node that runs reads exactly the input it needs
  const RunResult changed = fresh.run(tallies(2), keepNothing());
  REQUIRE(changed.ok());
  CHECK(changed.record("two").outcome == NodeOutcome::computed);
  CHECK(tallyReads == 1);
}

TEST_CASE("store: a kept value of a hit is read for the result", "[runtime][store]") {
  test::TempDir cache;
  {
    Runtime runtime(tallyRegistry(), {.cacheDir = cache.path()});
    REQUIRE(runtime.run(tallies()).ok());
  }
  tallyReads = 0;
  Runtime fresh(tallyRegistry(), {.cacheDir = cache.path()});
  RunOptions options;
  options.keep = [](const std::string& node, const std::string&, const TypeInfo&) { return node == "two"; };
  const RunResult result = fresh.run(tallies(), options);
  REQUIRE(result.ok());
  CHECK(result.output("two").as<Tally>().value == 7);
  CHECK_FALSE(result.hasOutput("one", "tally"));
  CHECK(tallyReads == 1);
}

TEST_CASE("store: a payload damaged after the hit is recomputed when a node needs it", "[runtime][store]") {
  test::TempDir cache;
  Digest startKey;
  {
    Runtime runtime(tallyRegistry(), {.cacheDir = cache.path()});
    const RunResult first = runtime.run(tallies(), keepNothing());
    REQUIRE(first.ok());
    startKey = first.record("start").key;
  }
  Runtime fresh(tallyRegistry(), {.cacheDir = cache.path()});
  // a hit: the header is good, so the damage shows only when the value is read
  const auto entry = DiskCache(cache.path()).entryPath(startKey);
  const auto size = std::filesystem::file_size(entry);
  {
    std::fstream file(entry, std::ios::in | std::ios::out | std::ios::binary);
    file.seekp(static_cast<std::streamoff>(size - 1));
    file.write("\x7f", 1);
  }
  // `one` changes, so it runs and reads start's damaged value
  const Pipeline changed = loadPipelineText("pcflow: 1\nnodes:\n"
                                            "  start: { type: Start, params: { value: 5 } }\n"
                                            "  one: { type: Add, in: { tally: start }, params: { by: 10 } }\n",
                                            tallyRegistry());
  const RunResult result = fresh.run(changed);
  REQUIRE(result.ok());
  CHECK(result.record("start").outcome == NodeOutcome::computed);
  REQUIRE(result.record("start").warnings.size() == 1);
  CHECK_THAT(result.record("start").warnings[0], Catch::Contains("fails its checksum"));
  CHECK(result.output("one").as<Tally>().value == 15);
  // the recomputed entry replaced the damaged one
  Runtime again(tallyRegistry(), {.cacheDir = cache.path()});
  CHECK(again.run(changed).record("start").outcome == NodeOutcome::diskHit);
}

TEST_CASE("store: the cap evicts the least recently used entries after a run that stored something", "[runtime][store]") {
  test::TempDir cache;
  auto start = [](int value) {
    return loadPipelineText("pcflow: 1\nnodes:\n  start: { type: Start, params: { value: " + std::to_string(value) + " } }\n",
                            tallyRegistry());
  };
  std::vector<std::filesystem::path> entries;
  {
    Runtime uncapped(tallyRegistry(), {.cacheDir = cache.path(), .cacheMaxBytes = 0});
    for (int value : {1, 2}) {
      const RunResult result = uncapped.run(start(value));
      REQUIRE(result.ok());
      entries.push_back(DiskCache(cache.path()).entryPath(result.record("start").key));
    }
  }
  // the entry for 1 was used longest ago
  const auto now = std::filesystem::file_time_type::clock::now();
  std::filesystem::last_write_time(entries[0], now - std::chrono::hours(2));
  std::filesystem::last_write_time(entries[1], now - std::chrono::hours(1));
  const auto entryBytes = std::filesystem::file_size(entries[0]);
  REQUIRE(std::filesystem::file_size(entries[1]) == entryBytes);  // same shape: same size

  Runtime capped(tallyRegistry(), {.cacheDir = cache.path(), .cacheMaxBytes = 2 * entryBytes});
  const RunResult third = capped.run(start(3));
  REQUIRE(third.ok());
  CHECK_FALSE(std::filesystem::exists(entries[0]));
  CHECK(std::filesystem::exists(entries[1]));
  CHECK(std::filesystem::exists(DiskCache(cache.path()).entryPath(third.record("start").key)));

  // a run that stores nothing leaves the store alone, over the cap or not
  Runtime tight(tallyRegistry(), {.cacheDir = cache.path(), .cacheMaxBytes = 1});
  REQUIRE(tight.run(start(3)).record("start").outcome == NodeOutcome::diskHit);
  CHECK(std::filesystem::exists(entries[1]));
}

// ---- content-addressed blobs ---------------------------------------------------

namespace {

constexpr std::size_t kPoints = 20000;  // 480 kB of positions: a blob

PointCloud gridCloud() {
  std::vector<Vec3> positions;
  for (std::size_t i = 0; i < kPoints; ++i)
    positions.emplace_back(static_cast<double>(i % 200), static_cast<double>(i / 200), 0.0);
  return PointCloud(std::move(positions));
}

std::unique_ptr<CachedOutputs> holding(const PointCloud& cloud) {
  auto outputs = std::make_unique<CachedOutputs>();
  outputs->set("points", Value::of(cloud), digestValue(cloud));
  return outputs;
}

Digest keyOf(int n) { return Hasher().text("test key").u64(static_cast<std::uint64_t>(n)).finish(); }

// Sample (20000 points) -> KNN with `k` neighbors.
Pipeline sampleAndKnn(int k) {
  return loadPipelineText("pcflow: 1\nnodes:\n"
                          "  sample: { type: Sample, params: { n: 20000 } }\n"
                          "  knn: { type: KNN, in: { points: sample }, params: { k: " + std::to_string(k) + " } }\n",
                          tallyRegistry());
}

// Runs sampleAndKnn(8) into the store at `cache`; the digest of the sample's positions blob.
Digest storeSampleAndKnn(const std::filesystem::path& cache) {
  Runtime runtime(tallyRegistry(), {.cacheDir = cache});
  const RunResult first = runtime.run(sampleAndKnn(8));
  REQUIRE(first.ok());
  const auto& cloud = first.output("sample").as<PointCloud>();
  return digestOf(cloud.positions().data(), cloud.size() * sizeof(Vec3));
}

}  // namespace

TEST_CASE("store: an array shared by two nodes' outputs is stored once", "[runtime][store]") {
  test::TempDir root;
  const DiskCache cache(root.path());
  const PointCloud cloud = gridCloud();
  const PointCloud withHeight = cloud.with(Column::scalars("height", std::vector<double>(kPoints, 1.5)));
  cache.store(keyOf(1), *holding(cloud));
  cache.store(keyOf(2), *holding(withHeight));

  const auto stats = cache.stats();
  CHECK(stats.entries == 2);
  CHECK(stats.blobs == 2);  // the positions once, and `height`
  CHECK(stats.blobBytes == kPoints * (sizeof(Vec3) + sizeof(double)));
  CHECK(stats.referencedBlobBytes == kPoints * (2 * sizeof(Vec3) + sizeof(double)));
  CHECK(stats.entryBytes < 4096);  // the entries are skeletons
  CHECK(std::filesystem::exists(cache.blobPath(digestOf(cloud.positions().data(), kPoints * sizeof(Vec3)))));

  const auto loaded = cache.load(keyOf(2), tallyRegistry());
  REQUIRE(loaded);
  CHECK(loaded->value("points").digest() == digestValue(withHeight));
}

TEST_CASE("store: a damaged or missing blob is a miss that the producer recomputes", "[runtime][store]") {
  test::TempDir cache;
  const Digest positions = storeSampleAndKnn(cache.path());
  const auto blob = DiskCache(cache.path()).blobPath(positions);
  REQUIRE(std::filesystem::exists(blob));
  const std::string good = test::readFile(blob);
  for (const std::string how : {"flipped", "missing"}) {
    INFO(how);
    if (how == "flipped") {
      std::string bad = good;
      bad[bad.size() / 2] ^= 0x01;
      test::writeFile(blob, bad);
    } else {
      std::filesystem::remove(blob);
    }
    // knn changes, so it runs and reads sample's stored cloud
    Runtime fresh(tallyRegistry(), {.cacheDir = cache.path()});
    const RunResult result = fresh.run(sampleAndKnn(how == "flipped" ? 6 : 7));
    REQUIRE(result.ok());
    CHECK(result.record("sample").outcome == NodeOutcome::computed);
    REQUIRE(result.record("sample").warnings.size() == 1);
    CHECK_THAT(result.record("sample").warnings[0],
               Catch::Contains(how == "flipped" ? "fails its digest" : "is missing"));
    // the recomputed sample stored its blob again, whole
    CHECK(test::readFile(blob) == good);
    Runtime again(tallyRegistry(), {.cacheDir = cache.path()});
    CHECK(again.run(sampleAndKnn(5)).record("sample").outcome == NodeOutcome::diskHit);
  }
}

TEST_CASE("store: a blob goes with the last entry that refers to it, and orphans are swept", "[runtime][store]") {
  test::TempDir root;
  const DiskCache cache(root.path());
  const PointCloud cloud = gridCloud();
  const PointCloud withHeight = cloud.with(Column::scalars("height", std::vector<double>(kPoints, 1.5)));
  cache.store(keyOf(1), *holding(withHeight));
  cache.store(keyOf(2), *holding(cloud));
  const auto now = std::filesystem::file_time_type::clock::now();
  std::filesystem::last_write_time(cache.entryPath(keyOf(1)), now - std::chrono::hours(2));

  // over a cap that fits one entry and its blob: the older entry goes, and
  // `height` with it; the positions stay, entry 2 refers to them
  const auto cloudBytes = kPoints * sizeof(Vec3) + std::filesystem::file_size(cache.entryPath(keyOf(2)));
  const auto evicted = cache.evict(cloudBytes);
  CHECK(evicted.removedEntries == 1);
  CHECK(evicted.removedBlobs == 1);
  CHECK(cache.stats().blobs == 1);
  REQUIRE(cache.load(keyOf(2), tallyRegistry()));
  CHECK(cache.load(keyOf(2), tallyRegistry())->value("points").digest() == digestValue(cloud));

  // a blob no entry refers to (a run stopped before storing its entry) is
  // left while it is young, then swept
  const Digest stray = digestOf("stray", 5);
  std::filesystem::create_directories(cache.blobPath(stray).parent_path());
  test::writeFile(cache.blobPath(stray), "stray");
  CHECK(cache.gc(std::nullopt, std::nullopt).removedBlobs == 0);
  std::filesystem::last_write_time(cache.blobPath(stray), now - std::chrono::hours(1));
  const auto swept = cache.gc(std::nullopt, std::nullopt);
  CHECK(swept.removedBlobs == 1);
  CHECK_FALSE(std::filesystem::exists(cache.blobPath(stray)));
  CHECK(cache.stats().blobs == 1);

  const auto emptied = cache.gc(0, std::nullopt);
  CHECK(emptied.removedEntries == 1);
  CHECK(emptied.removedBlobs == 1);
  CHECK(cache.stats().blobBytes == 0);
}

// Found by the hostile review: what else may sit at a blob's or an entry's
// name, and how the store gets past it.
TEST_CASE("store: a folder, a FIFO or a resized file at a blob's name is replaced by the next store", "[runtime][store]") {
  test::TempDir cache;
  const Digest positions = storeSampleAndKnn(cache.path());
  const auto blob = DiskCache(cache.path()).blobPath(positions);
  const std::string good = test::readFile(blob);
  int k = 3;
  for (const std::string how : {"folder", "fifo", "half"}) {
    INFO(how);
    std::filesystem::remove_all(blob);
    if (how == "folder") {
      std::filesystem::create_directories(blob);
      test::writeFile(blob / "x", "x");
    } else if (how == "fifo") {
      REQUIRE(::mkfifo(blob.c_str(), 0600) == 0);
    } else {
      test::writeFile(blob, good.substr(0, good.size() / 2));
    }
    Runtime fresh(tallyRegistry(), {.cacheDir = cache.path()});
    const RunResult result = fresh.run(sampleAndKnn(++k));
    REQUIRE(result.ok());
    CHECK(result.record("sample").outcome == NodeOutcome::computed);
    for (const auto& warning : result.record("sample").warnings) CHECK_THAT(warning, !Catch::Contains("could not store"));
    CHECK(test::readFile(blob) == good);
    Runtime again(tallyRegistry(), {.cacheDir = cache.path()});
    CHECK(again.run(sampleAndKnn(++k)).record("sample").outcome == NodeOutcome::diskHit);
  }
}

TEST_CASE("store: a FIFO at an entry's or the stat cache's name is no hit and no hang", "[runtime][store]") {
  test::TempDir cache;
  test::TempDir data;
  const auto input = data / "points.xyz";
  test::writeFile(input, "0 0 0\n1 0 0\n0 1 0\n1 1 0\n");
  const Pipeline pipeline = loadPipelineText(
      "pcflow: 1\nnodes:\n  raw: { type: ReadPoints, params: { path: " + input.string() + " } }\n", tallyRegistry());
  Digest key;
  {
    Runtime runtime(tallyRegistry(), {.cacheDir = cache.path()});
    key = runtime.run(pipeline).record("raw").key;
  }
  const DiskCache store(cache.path());
  const auto entry = store.entryPath(key);
  const auto statCache = store.namespaceDir() / "file-digests.txt";
  REQUIRE(std::filesystem::exists(statCache));
  for (const auto& path : {entry, statCache}) {
    std::filesystem::remove(path);
    REQUIRE(::mkfifo(path.c_str(), 0600) == 0);
  }
  Runtime fresh(tallyRegistry(), {.cacheDir = cache.path()});
  const RunResult result = fresh.run(pipeline);
  REQUIRE(result.ok());
  CHECK(result.record("raw").outcome == NodeOutcome::computed);
  CHECK(std::filesystem::is_regular_file(entry));
  CHECK(std::filesystem::is_regular_file(statCache));
}
