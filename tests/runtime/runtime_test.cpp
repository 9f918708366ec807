// The scheduler and the caches, end to end on small test pipelines: what is
// recomputed, what is served from memory or disk, and what failures and
// cancellation leave behind.
#include <catch2/catch.hpp>

#include <fstream>
#include <mutex>
#include <thread>
#include <utility>

#include "pcflow/geometry/io/atomic_file.hpp"
#include "pcflow/graph/point_cloud.hpp"
#include "pcflow/nodes/builtin.hpp"
#include "pcflow/runtime/disk_cache.hpp"
#include "pcflow/runtime/runtime.hpp"
#include "support/test_nodes.hpp"

using namespace pcflow;
using pcflow::test::executions;
using pcflow::test::testRegistry;

namespace {

// line -> offset -> clamp -> merge(a: clamp, b: other)
const char* kChain = R"(pcflow: 1
name: chain
params:
  dx: { default: 1 }
  max: { default: 100 }
nodes:
  line: { type: Line, params: { value: 1, n: 20 } }
  other: { type: Line, params: { value: 7, n: 5 } }
  offset: { type: Offset, in: { points: line }, params: { dx: "${dx}" } }
  clamp: { type: Clamp, in: { points: offset }, params: { max: "${max}" } }
  merge: { type: Merge, in: { a: clamp, b: other } }
)";

Pipeline chain(std::vector<std::string> overrides = {}) {
  return loadPipelineText(kChain, testRegistry(), {.overrides = std::move(overrides)});
}

std::map<std::string, NodeOutcome> outcomes(const RunResult& result) {
  std::map<std::string, NodeOutcome> map;
  for (const auto& record : result.records()) map[record.id] = record.outcome;
  return map;
}

}  // namespace

TEST_CASE("an identical rerun is served entirely from the memory cache", "[runtime]") {
  test::resetExecutions();
  Runtime runtime(testRegistry());
  const Pipeline pipeline = chain();
  const RunResult first = runtime.run(pipeline);
  REQUIRE(first.ok());
  for (const auto& [id, outcome] : outcomes(first)) CHECK(outcome == NodeOutcome::computed);
  CHECK(executions("Line") == 2);

  const RunResult second = runtime.run(pipeline);
  REQUIRE(second.ok());
  for (const auto& [id, outcome] : outcomes(second)) CHECK(outcome == NodeOutcome::memoryHit);
  CHECK(executions("Line") == 2);  // nothing ran again
  CHECK(second.output("merge").digest() == first.output("merge").digest());
}

TEST_CASE("a fresh runtime with the same cache folder gets every node from disk", "[runtime]") {
  test::TempDir cache;
  test::resetExecutions();
  const Pipeline pipeline = chain();
  Digest merged;
  {
    Runtime runtime(testRegistry(), {.cacheDir = cache.path()});
    merged = runtime.run(pipeline).output("merge").digest();
  }
  Runtime fresh(testRegistry(), {.cacheDir = cache.path()});
  const RunResult result = fresh.run(pipeline);
  REQUIRE(result.ok());
  for (const auto& [id, outcome] : outcomes(result)) CHECK(outcome == NodeOutcome::diskHit);
  CHECK(executions("Merge") == 1);
  CHECK(result.output("merge").digest() == merged);
}

TEST_CASE("changing one parameter recomputes exactly that node and its descendants", "[runtime]") {
  Runtime runtime(testRegistry());
  REQUIRE(runtime.run(chain()).ok());
  const RunResult changed = runtime.run(chain({"offset.dx=2"}));
  REQUIRE(changed.ok());
  const auto outcome = outcomes(changed);
  CHECK(outcome.at("line") == NodeOutcome::memoryHit);
  CHECK(outcome.at("other") == NodeOutcome::memoryHit);
  CHECK(outcome.at("offset") == NodeOutcome::computed);
  CHECK(outcome.at("clamp") == NodeOutcome::computed);
  CHECK(outcome.at("merge") == NodeOutcome::computed);
}

TEST_CASE("an upstream rerun producing identical bytes leaves downstream cached", "[runtime]") {
  // clamp's max moves from 100 to 50: every x is at most 2, so its output
  // bytes are the same, and merge's key (built from input digests) too.
  Runtime runtime(testRegistry());
  REQUIRE(runtime.run(chain()).ok());
  const RunResult result = runtime.run(chain({"max=50"}));
  REQUIRE(result.ok());
  const auto outcome = outcomes(result);
  CHECK(outcome.at("offset") == NodeOutcome::memoryHit);
  CHECK(outcome.at("clamp") == NodeOutcome::computed);
  CHECK(outcome.at("merge") == NodeOutcome::memoryHit);
}

TEST_CASE("node ids, thread counts and progress settings are not part of the key", "[runtime]") {
  Runtime runtime(testRegistry());
  const RunResult a = runtime.run(loadPipelineText("pcflow: 1\nnodes:\n  one: { type: Line, params: { n: 3 } }\n", testRegistry()),
                                  {.threads = 1});
  const RunResult b = runtime.run(loadPipelineText("pcflow: 1\nnodes:\n  two: { type: Line, params: { n: 3 } }\n", testRegistry()),
                                  {.threads = 2});
  CHECK(b.record("two").outcome == NodeOutcome::memoryHit);
  CHECK(a.record("one").key == b.record("two").key);
}

namespace {

std::vector<std::filesystem::path> entryFiles(const std::filesystem::path& cacheDir) {
  std::vector<std::filesystem::path> files;
  for (const auto& item : std::filesystem::recursive_directory_iterator(cacheDir))
    if (item.path().extension() == ".entry") files.push_back(item.path());
  return files;
}

}  // namespace

TEST_CASE("truncated and bit-flipped disk entries are misses, recomputed and replaced", "[runtime]") {
  test::TempDir cache;
  const Pipeline pipeline = loadPipelineText("pcflow: 1\nnodes:\n  line: { type: Line, params: { n: 50 } }\n", testRegistry());
  Digest expected;
  {
    Runtime runtime(testRegistry(), {.cacheDir = cache.path()});
    expected = runtime.run(pipeline).output("line").digest();
  }
  const auto files = entryFiles(cache.path());
  REQUIRE(files.size() == 1);
  const auto size = std::filesystem::file_size(files[0]);

  auto damage = [&](const std::string& how) {
    if (how == "truncate") {
      std::filesystem::resize_file(files[0], size - 7);
    } else {
      std::fstream file(files[0], std::ios::in | std::ios::out | std::ios::binary);
      file.seekg(static_cast<std::streamoff>(size - 100));
      char byte = 0;
      file.read(&byte, 1);
      byte = static_cast<char>(byte ^ 0x10);
      file.seekp(static_cast<std::streamoff>(size - 100));
      file.write(&byte, 1);
    }
  };
  for (const std::string how : {"truncate", "flip", "flip-header"}) {
    INFO(how);
    if (how == "flip-header") {
      std::fstream file(files[0], std::ios::in | std::ios::out | std::ios::binary);
      file.seekp(20);
      file.write("\x7f", 1);
    } else {
      damage(how);
    }
    Runtime runtime(testRegistry(), {.cacheDir = cache.path()});
    const RunResult result = runtime.run(pipeline);
    REQUIRE(result.ok());
    CHECK(result.record("line").outcome == NodeOutcome::computed);
    CHECK(result.output("line").digest() == expected);
    // the damaged entry was replaced by a good one
    Runtime again(testRegistry(), {.cacheDir = cache.path()});
    CHECK(again.run(pipeline).record("line").outcome == NodeOutcome::diskHit);
  }
}

TEST_CASE("nondeterministic nodes are never cached", "[runtime]") {
  test::resetExecutions();
  Runtime runtime(testRegistry());
  const Pipeline pipeline = loadPipelineText("pcflow: 1\nnodes:\n  noise: { type: Noise }\n", testRegistry());
  CHECK(runtime.run(pipeline).record("noise").outcome == NodeOutcome::uncached);
  CHECK(runtime.run(pipeline).record("noise").outcome == NodeOutcome::uncached);
  CHECK(executions("Noise") == 2);
}

TEST_CASE("useCache = false (--no-cache) computes every node", "[runtime]") {
  test::resetExecutions();
  Runtime runtime(testRegistry());
  runtime.run(chain());
  const RunResult result = runtime.run(chain(), {.useCache = false});
  for (const auto& [id, outcome] : outcomes(result)) CHECK(outcome == NodeOutcome::uncached);
  CHECK(executions("Line") == 4);
}

TEST_CASE("a failing node is reported by id and type, and its descendants do not run", "[runtime]") {
  const Pipeline pipeline = loadPipelineText(R"(pcflow: 1
nodes:
  line: { type: Line }
  bad: { type: Fail, in: { points: line } }
  after: { type: Offset, in: { points: bad } }
)",
                                             testRegistry());
  Runtime runtime(testRegistry());
  const RunResult result = runtime.run(pipeline);
  CHECK_FALSE(result.ok());
  CHECK_FALSE(result.cancelled());
  CHECK(result.error() == "node 'bad' (Fail): boom");
  CHECK(result.record("bad").outcome == NodeOutcome::failed);
  CHECK(result.record("after").outcome == NodeOutcome::notRun);
}

TEST_CASE("independent nodes run concurrently", "[runtime]") {
  // Each Meet node waits for the other: they can only both finish if the
  // scheduler runs them at the same time.
  test::resetExecutions();
  const Pipeline pipeline = loadPipelineText(R"(pcflow: 1
nodes:
  line: { type: Line }
  left: { type: Meet, in: { points: line }, params: { tag: 1 } }
  right: { type: Meet, in: { points: line }, params: { tag: 2 } }
)",
                                             testRegistry());
  Runtime runtime(testRegistry());
  const RunResult result = runtime.run(pipeline, {.threads = 2});
  INFO(result.error());
  CHECK(result.ok());
}

TEST_CASE("cancel() stops a running node: nothing downstream runs, no output file appears", "[runtime]") {
  test::TempDir folder;
  const std::string yaml = "pcflow: 1\nnodes:\n  line: { type: Line }\n  slow: { type: Slow, in: { points: line }, params: { seconds: 30 } }\n"
                           "  save: { type: WritePoints, in: { points: slow }, params: { path: " +
                           (folder / "out.ply").string() + " } }\n";
  const Pipeline pipeline = loadPipelineText(yaml, testRegistry());
  Runtime runtime(testRegistry());
  std::thread canceller([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    runtime.cancel();
  });
  const auto started = std::chrono::steady_clock::now();
  const RunResult result = runtime.run(pipeline);
  canceller.join();
  CHECK(result.cancelled());
  CHECK_FALSE(result.ok());
  CHECK(result.record("slow").outcome == NodeOutcome::cancelled);
  CHECK(result.record("save").outcome != NodeOutcome::computed);
  CHECK(std::chrono::steady_clock::now() - started < std::chrono::seconds(10));
  CHECK(std::filesystem::is_empty(folder.path()));
}

TEST_CASE("a host binds an in-memory cloud to a source node", "[runtime]") {
  const Pipeline pipeline = loadPipelineText(R"(pcflow: 1
nodes:
  cloud: { type: Input }
  moved: { type: Offset, in: { points: cloud }, params: { dx: 0.5 } }
)",
                                             testRegistry());
  Runtime runtime(testRegistry());
  RunOptions options;
  options.bindings["cloud"] = Value::of(PointCloud(std::vector<Vec3>{{1, 2, 3}}));
  const RunResult result = runtime.run(pipeline, options);
  REQUIRE(result.ok());
  CHECK(result.record("cloud").outcome == NodeOutcome::bound);
  CHECK(result.output("moved").as<PointCloud>().positions()[0].x() == 1.5);

  SECTION("an unbound Input explains how to bind it") {
    const RunResult unbound = runtime.run(pipeline);
    CHECK_FALSE(unbound.ok());
    CHECK_THAT(unbound.error(), Catch::Contains("bind one with RunOptions::bindings"));
  }
  SECTION("binding to a node the pipeline lacks is refused") {
    RunOptions wrong;
    wrong.bindings["nope"] = options.bindings["cloud"];
    const RunResult refused = runtime.run(pipeline, wrong);
    CHECK_FALSE(refused.ok());
    CHECK_THAT(refused.error(), Catch::Contains("unknown node 'nope'"));
  }
  SECTION("a bound cloud must carry the columns its Input declares") {
    const Pipeline declared = loadPipelineText("pcflow: 1\nnodes:\n  cloud: { type: Input, params: { columns: [normal] } }\n", testRegistry());
    const RunResult missing = runtime.run(declared, options);
    CHECK_FALSE(missing.ok());
    CHECK_THAT(missing.error(), Catch::Contains("lacks the declared column 'normal'"));
  }
}

TEST_CASE("keep() decides which outputs survive the run", "[runtime]") {
  Runtime runtime(testRegistry());
  RunOptions options;
  options.keep = [](const std::string& node, const std::string&, const TypeInfo&) { return node == "merge"; };
  const RunResult result = runtime.run(chain(), options);
  REQUIRE(result.ok());
  CHECK(result.hasOutput("merge", "points"));
  CHECK_FALSE(result.hasOutput("offset", "points"));
}

namespace {

// Built-in nodes plus:
//   Warns           source of one point; warns "first", "second", "third"
//   WriteTampered   sink: writes "written" to `path` through AtomicFile, then
//                   something else overwrites it with "tampered"
const Registry& sideEffectRegistry() {
  static const Registry types = [] {
    Registry built;
    registerBuiltinNodes(built);
    built.add(NodeSpec("Warns", "test: warns thrice").output("points", typeOf<PointCloud>()), [](NodeContext& context) {
      for (const char* warning : {"first", "second", "third"}) context.warn(warning);
      context.set("points", PointCloud(std::vector<Vec3>{{0, 0, 0}}));
    });
    built.add(NodeSpec("WriteTampered", "test: a written file changed behind the node's back")
                  .param(Param::outputPath("path")),
              [](NodeContext& context) {
                AtomicFile file(context.text("path"));
                file.stream() << "written";
                context.wrote(file.commit());
                test::writeFile(context.text("path"), "tampered");
              });
    return built;
  }();
  return types;
}

class WarningLog final : public ProgressListener {
 public:
  void warning(const std::string& id, const std::string& message) override {
    std::lock_guard lock(mutex_);
    lines_.push_back(id + ": " + message);
  }
  std::vector<std::string> take() {
    std::lock_guard lock(mutex_);
    return std::exchange(lines_, {});
  }

 private:
  std::mutex mutex_;
  std::vector<std::string> lines_;
};

}  // namespace

TEST_CASE("a cache hit replays the node's warnings, marked as cached", "[runtime]") {
  test::TempDir cache;
  const Pipeline pipeline = loadPipelineText("pcflow: 1\nnodes:\n  warns: { type: Warns }\n", sideEffectRegistry());
  const std::vector<std::string> cached{"(cached) first", "(cached) second", "(cached) third"};
  WarningLog log;
  Runtime runtime(sideEffectRegistry(), {.cacheDir = cache.path()});
  const RunResult first = runtime.run(pipeline, {.progress = &log});
  CHECK(first.record("warns").warnings == std::vector<std::string>{"first", "second", "third"});
  CHECK(log.take() == std::vector<std::string>{"warns: first", "warns: second", "warns: third"});

  const RunResult fromMemory = runtime.run(pipeline, {.progress = &log});
  CHECK(fromMemory.record("warns").outcome == NodeOutcome::memoryHit);
  CHECK(fromMemory.record("warns").warnings == cached);
  CHECK(log.take() == std::vector<std::string>{"warns: (cached) first", "warns: (cached) second", "warns: (cached) third"});

  Runtime fresh(sideEffectRegistry(), {.cacheDir = cache.path()});
  const RunResult fromDisk = fresh.run(pipeline, {.progress = &log});
  CHECK(fromDisk.record("warns").outcome == NodeOutcome::diskHit);
  CHECK(fromDisk.record("warns").warnings == cached);
  CHECK(log.take().size() == 3);
}

TEST_CASE("a sink's record holds the digest of the bytes it wrote, not of what the file holds later", "[runtime]") {
  test::TempDir folder;
  const Pipeline pipeline = loadPipelineText(
      "pcflow: 1\nnodes:\n  save: { type: WriteTampered, params: { path: " + (folder / "out.txt").string() + " } }\n",
      sideEffectRegistry());
  Runtime runtime(sideEffectRegistry());
  CHECK(runtime.run(pipeline).record("save").outcome == NodeOutcome::computed);
  // the file no longer holds what the sink wrote: the sink is not a hit
  CHECK(runtime.run(pipeline).record("save").outcome == NodeOutcome::computed);
}

TEST_CASE("an input file edited in place, same size, mtime restored, is read again", "[runtime]") {
  test::TempDir folder, cache;
  const std::filesystem::path file = folder / "points.xyz";
  test::writeFile(file, "0 0 0\n1 0 0\n");
  const auto old = std::filesystem::last_write_time(file) - std::chrono::hours(1);
  std::filesystem::last_write_time(file, old);
  // past the tick of that change, so the file's first hash is trusted
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  const Pipeline pipeline =
      loadPipelineText("pcflow: 1\nnodes:\n  raw: { type: ReadPoints, params: { path: " + file.string() + " } }\n",
                       testRegistry());
  {
    Runtime runtime(testRegistry(), {.cacheDir = cache.path()});
    REQUIRE(runtime.run(pipeline).output("raw").as<PointCloud>().positions()[1].x() == 1);
  }
  {
    std::fstream edit(file, std::ios::in | std::ios::out | std::ios::binary);
    edit << "0 0 0\n2 0 0\n";
  }
  std::filesystem::last_write_time(file, old);  // `touch -r`
  Runtime runtime(testRegistry(), {.cacheDir = cache.path()});
  const RunResult result = runtime.run(pipeline);
  CHECK(result.record("raw").outcome == NodeOutcome::computed);
  CHECK(result.output("raw").as<PointCloud>().positions()[1].x() == 2);
}
