// pcflow validate | nodes | describe | graph | fmt, and cache and snapshot
// management through the command line.
#include <catch2/catch.hpp>

#include <unistd.h>

#include <chrono>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "support/cli.hpp"
#include "support/files.hpp"
#include "support/test_nodes.hpp"

using pcflow::test::runCli;

namespace {
const std::string kDemo = std::string(PCFLOW_SOURCE_DIR) + "/pipelines/demo.yaml";
}

TEST_CASE("pcflow nodes and describe list every node type and its schema", "[cli]") {
  const auto nodes = runCli({"nodes"});
  REQUIRE(nodes.exitCode == 0);
  for (const char* type : {"ReadPoints", "WritePoints", "Sample", "AddNoise", "KNN", "PCAFrame", "Compare", "WriteTable",
                           "AttachColumns", "Input"})
    CHECK_THAT(nodes.out, Catch::Contains(type));

  const auto json = runCli({"describe", "PCAFrame", "--json"});
  REQUIRE(json.exitCode == 0);
  const auto schema = nlohmann::json::parse(json.out);
  CHECK(schema.at("type") == "PCAFrame");
  CHECK(schema.at("outputs").size() == 2);
  CHECK(schema.at("params").at(1).at("default") == "auto");

  const auto unknown = runCli({"describe", "PCAFrames"});
  CHECK(unknown.exitCode == 2);
  CHECK_THAT(unknown.err, Catch::Contains("did you mean \"PCAFrame\"?"));
}

TEST_CASE("pcflow graph prints dot and mermaid with every node and wire", "[cli]") {
  const auto dot = runCli({"graph", kDemo, "--format", "dot"});
  REQUIRE(dot.exitCode == 0);
  CHECK_THAT(dot.out, Catch::StartsWith("digraph \"demo\" {"));
  CHECK_THAT(dot.out, Catch::Contains("\"knn\" -> \"pca\" [label=\"neighbors\"]"));
  CHECK_THAT(dot.out, Catch::Contains("k=16"));
  const auto mermaid = runCli({"graph", kDemo, "--format", "mermaid"});
  REQUIRE(mermaid.exitCode == 0);
  CHECK_THAT(mermaid.out, Catch::Contains("n3[\"pca<br/>PCAFrame\"]"));
  CHECK_THAT(mermaid.out, Catch::Contains("n3 -->|points -> estimate| n4"));
}

TEST_CASE("pcflow fmt: one canonical form, --check and --in-place", "[cli]") {
  pcflow::test::TempDir work;
  const auto file = work / "messy.yaml";
  pcflow::test::writeFile(file, "# header comment\nnodes:\n  b:   {in: {points: a}, type: KNN}\n  # the source\n  a: {type: Sample,\n      params: {n: 50}}\npcflow: 1\n");
  CHECK(runCli({"fmt", "--check", file.string()}).exitCode == 1);
  const auto printed = runCli({"fmt", file.string()});
  REQUIRE(printed.exitCode == 0);
  CHECK(printed.out ==
        "# header comment\npcflow: 1\nnodes:\n  b:\n    type: KNN\n    in: { points: a }\n  # the source\n  a:\n    type: Sample\n    params: { n: 50 }\n");
  REQUIRE(runCli({"fmt", "--in-place", file.string()}).exitCode == 0);
  CHECK(runCli({"fmt", "--check", file.string()}).exitCode == 0);
  CHECK(runCli({"validate", file.string()}).exitCode == 0);
}

TEST_CASE("pcflow cache ls, stats, gc and clear manage the store", "[cli]") {
  pcflow::test::TempDir work;
  const std::string cache = (work / "cache").string();
  REQUIRE(runCli({"run", kDemo, "--cache-dir", cache, "--progress", "none", "-q"}, {.cwd = work.path()}).exitCode == 0);
  const auto ls = runCli({"cache", "ls", "--cache-dir", cache});
  REQUIRE(ls.exitCode == 0);
  for (const char* node : {"sample", "knn", "pca", "save"}) CHECK_THAT(ls.out, Catch::Contains(node));
  CHECK_THAT(runCli({"cache", "stats", "--cache-dir", cache}).out, Catch::Contains("entries: 8"));
  CHECK(std::filesystem::exists(work / "cache/runs"));  // the run's record, for `pcflow graph --explain`
  // a namespace left by another build is stale: gc removes it and nothing else of ours
  std::filesystem::create_directories(work / "cache/v1-0123456789abcdef/objects");
  pcflow::test::writeFile(work / "cache/v1-0123456789abcdef/objects/x.entry", "old");
  std::filesystem::create_directories(work / "cache/keep-me");
  CHECK_THAT(runCli({"cache", "stats", "--cache-dir", cache}).out, Catch::Contains("stale builds: 1"));
  CHECK_THAT(runCli({"cache", "gc", "--cache-dir", cache}).out, Catch::Contains("removed 1 entries"));
  CHECK_THAT(runCli({"cache", "gc", "--cache-dir", cache, "--max-size", "0"}).out, Catch::Contains("removed 8 entries"));
  CHECK(runCli({"cache", "gc", "--cache-dir", cache, "--max-age", "3x"}).exitCode == 2);
  REQUIRE(runCli({"run", kDemo, "--cache-dir", cache, "--progress", "none", "-q"}, {.cwd = work.path()}).exitCode == 0);
  CHECK_THAT(runCli({"cache", "clear", "--cache-dir", cache}).out, Catch::Contains("removed 8 entries") && Catch::Contains("; 1 run records"));
  CHECK_FALSE(std::filesystem::exists(work / "cache/runs"));
  CHECK(std::filesystem::exists(work / "cache/keep-me"));  // not ours: left alone
}

TEST_CASE("pcflow snapshot record, check, accept", "[cli]") {
  pcflow::test::TempDir work;
  const std::string dir = (work / "snaps").string();
  REQUIRE(runCli({"snapshot", "record", kDemo, "--dir", dir, "--set", "n=3000"}).exitCode == 0);
  CHECK(std::filesystem::exists(work / "snaps/demo/save.points.snap.json"));
  CHECK(runCli({"snapshot", "check", kDemo, "--dir", dir, "--set", "n=3000"}).exitCode == 0);
  const auto mismatch = runCli({"snapshot", "check", kDemo, "--dir", dir, "--set", "n=3001"});
  CHECK(mismatch.exitCode == 1);
  CHECK_THAT(mismatch.out, Catch::Contains("MISMATCH save.points"));
  CHECK_THAT(mismatch.out, Catch::Contains("point count: expected 3000, got 3001"));
  const auto review = runCli({"snapshot", "review", "--dir", dir});
  CHECK_THAT(review.out, Catch::Contains("3 pending"));
  CHECK(runCli({"snapshot", "accept", kDemo, "--dir", dir}).exitCode == 0);
  CHECK(runCli({"snapshot", "check", kDemo, "--dir", dir, "--set", "n=3001"}).exitCode == 0);
  SECTION("under CI=true nothing is written") {
    const auto ci = runCli({"snapshot", "check", kDemo, "--dir", dir, "--set", "n=3002"}, {.env = {"CI=true"}});
    CHECK(ci.exitCode == 1);
    CHECK(runCli({"snapshot", "review", "--dir", dir}).out == "no pending snapshots\n");
    CHECK(runCli({"snapshot", "record", kDemo, "--dir", dir}, {.env = {"CI=true"}}).exitCode == 1);
  }
}

// Found by the hostile review of the blob store: sizes and ages past what a
// clock or a 64-bit count holds meant "remove everything".
TEST_CASE("pcflow cache gc: a huge size or age keeps everything, and non-numbers are refused", "[cli]") {
  pcflow::test::TempDir work;
  const std::string cache = (work / "cache").string();
  REQUIRE(runCli({"run", kDemo, "--cache-dir", cache, "--progress", "none", "-q"}, {.cwd = work.path()}).exitCode == 0);
  for (const char* age : {"365000d", "9999999999s", "1e30d"}) {
    INFO(age);
    CHECK_THAT(runCli({"cache", "gc", "--cache-dir", cache, "--max-age", age}).out, Catch::Contains("removed 0 entries"));
  }
  for (const char* size : {"18446744073709551615", "99999999999999999999", "1e30", "16777216T"}) {
    INFO(size);
    CHECK_THAT(runCli({"cache", "gc", "--cache-dir", cache, "--max-size", size}).out, Catch::Contains("removed 0 entries"));
  }
  for (const char* bad : {"nan", "inf", ""}) {
    INFO("'" << bad << "'");
    CHECK(runCli({"cache", "gc", "--cache-dir", cache, "--max-size", bad}).exitCode == 2);
    CHECK(runCli({"cache", "gc", "--cache-dir", cache, "--max-age", bad}).exitCode == 2);
    CHECK(runCli({"run", kDemo, "--cache-dir", cache, "--cache-max-size", bad, "--progress", "none", "-q"},
                 {.cwd = work.path()}).exitCode == 2);
  }
  CHECK_THAT(runCli({"cache", "stats", "--cache-dir", cache}).out, Catch::Contains("entries: 8"));
}

TEST_CASE("pcflow cache clear leaves other programs' files in runs/ alone", "[cli]") {
  pcflow::test::TempDir work;
  const auto cache = work / "project";
  std::filesystem::create_directories(cache / "runs/exp1");
  pcflow::test::writeFile(cache / "runs/exp1/events.out", "important");
  pcflow::test::writeFile(cache / "runs/notes.md", "mine");
  REQUIRE(runCli({"run", kDemo, "--cache-dir", cache.string(), "--progress", "none", "-q"}, {.cwd = work.path()}).exitCode == 0);
  CHECK_THAT(runCli({"cache", "clear", "--cache-dir", cache.string()}).out, Catch::Contains("; 1 run records"));
  CHECK(std::filesystem::exists(cache / "runs/exp1/events.out"));
  CHECK(std::filesystem::exists(cache / "runs/notes.md"));
  // and with nothing of anyone's left, runs/ goes too
  std::filesystem::remove_all(cache / "runs/exp1");
  std::filesystem::remove(cache / "runs/notes.md");
  REQUIRE(runCli({"run", kDemo, "--cache-dir", cache.string(), "--progress", "none", "-q"}, {.cwd = work.path()}).exitCode == 0);
  REQUIRE(runCli({"cache", "clear", "--cache-dir", cache.string()}).exitCode == 0);
  CHECK_FALSE(std::filesystem::exists(cache / "runs"));
}

TEST_CASE("pcflow cache ls says an entry used in the future is, and clear says what it could not remove", "[cli]") {
  pcflow::test::TempDir work;
  const auto cache = work / "cache";
  REQUIRE(runCli({"run", kDemo, "--cache-dir", cache.string(), "--progress", "none", "-q"}, {.cwd = work.path()}).exitCode == 0);
  std::filesystem::path entry;
  for (const auto& item : std::filesystem::recursive_directory_iterator(cache))
    if (item.path().extension() == ".entry") entry = item.path();
  REQUIRE_FALSE(entry.empty());
  std::filesystem::last_write_time(entry, std::filesystem::file_time_type::clock::now() + std::chrono::hours(24 * 365));
  const auto ls = runCli({"cache", "ls", "--cache-dir", cache.string()});
  CHECK_THAT(ls.out, Catch::Contains("in the future"));

  if (::geteuid() == 0) {
    WARN("running as root, which may remove files from read-only folders: the refusal is not checked");
    return;
  }
  const auto objects = entry.parent_path();
  std::filesystem::permissions(objects, std::filesystem::perms::owner_read | std::filesystem::perms::owner_exec);
  const auto clear = runCli({"cache", "clear", "--cache-dir", cache.string()});
  std::filesystem::permissions(objects, std::filesystem::perms::owner_all);
  CHECK(clear.exitCode == 1);
  CHECK_THAT(clear.err, Catch::Contains("cannot remove"));
  CHECK_THAT(runCli({"cache", "stats", "--cache-dir", cache.string()}).out, !Catch::Contains("entries: 0"));
}
