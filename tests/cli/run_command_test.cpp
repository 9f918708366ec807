// `pcflow run` end to end on the shipped demo: progress, the result table,
// cache hits on a rerun, partial recomputation after --set, determinism
// across thread counts, exit codes and Ctrl-C.
#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include <map>
#include <sstream>

#include "support/cli.hpp"
#include "support/test_nodes.hpp"

using pcflow::test::CliOptions;
using pcflow::test::runCli;

namespace {

const std::string kDemo = std::string(PCFLOW_SOURCE_DIR) + "/pipelines/demo.yaml";

// The explain table's "cache" column by node id.
std::map<std::string, std::string> explainOutcomes(const std::string& out) {
  std::map<std::string, std::string> outcomes;
  std::istringstream lines(out.substr(out.find("explain ")));
  std::string line;
  while (std::getline(lines, line)) {
    if (line.rfind("| ", 0) != 0 || line.find("| node") == 0) continue;
    std::vector<std::string> cells;
    std::istringstream row(line.substr(1));
    std::string cell;
    while (std::getline(row, cell, '|')) {
      const auto begin = cell.find_first_not_of(' '), end = cell.find_last_not_of(' ');
      cells.push_back(begin == std::string::npos ? "" : cell.substr(begin, end - begin + 1));
    }
    if (cells.size() >= 3) outcomes[cells[0]] = cells[2];
  }
  return outcomes;
}

}  // namespace

TEST_CASE("the demo prints progress and its table, a rerun is all cache hits", "[cli]") {
  pcflow::test::TempDir work;
  const std::string cache = (work / "cache").string();
  const auto first = runCli({"run", kDemo, "--cache-dir", cache}, {.cwd = work.path()});
  INFO(first.err);
  REQUIRE(first.exitCode == 0);
  CHECK_THAT(first.err, Catch::Contains("[8/8]"));
  CHECK_THAT(first.out, Catch::Contains("| normal | rms_angle_deg |"));
  CHECK(std::filesystem::exists(work / "out/demo/normals.ply"));
  CHECK(std::filesystem::exists(work / "out/demo/errors.md"));

  const auto second = runCli({"run", kDemo, "--cache-dir", cache, "--explain"}, {.cwd = work.path()});
  REQUIRE(second.exitCode == 0);
  CHECK_THAT(second.out, Catch::Contains("8 of 8 nodes from the cache"));
  for (const auto& [node, outcome] : explainOutcomes(second.out)) {
    INFO(node);
    CHECK(outcome == "hit (disk)");
  }

  SECTION("--set knn.k=24 reruns knn and what depends on it, nothing else") {
    const auto changed = runCli({"run", kDemo, "--cache-dir", cache, "--explain", "--set", "knn.k=24"}, {.cwd = work.path()});
    REQUIRE(changed.exitCode == 0);
    const auto outcome = explainOutcomes(changed.out);
    CHECK(outcome.at("sample") == "hit (disk)");
    CHECK(outcome.at("noisy") == "hit (disk)");
    for (const char* node : {"knn", "pca", "errors", "table", "save", "picture"}) {
      INFO(node);
      CHECK(outcome.at(node) == "miss");
    }
  }
  SECTION("a deleted output file makes its sink run again") {
    std::filesystem::remove(work / "out/demo/normals.ply");
    const auto rerun = runCli({"run", kDemo, "--cache-dir", cache, "--explain"}, {.cwd = work.path()});
    REQUIRE(rerun.exitCode == 0);
    CHECK(explainOutcomes(rerun.out).at("save") == "miss");
    CHECK(std::filesystem::exists(work / "out/demo/normals.ply"));
  }
}

TEST_CASE("the demo gives the same bytes at 1 and 2 threads", "[cli]") {
  pcflow::test::TempDir work;
  for (const char* threads : {"1", "2"}) {
    const auto result = runCli({"run", kDemo, "--no-cache", "--threads", threads, "--set", std::string("out=out/t") + threads,
                                "--progress", "none"},
                               {.cwd = work.path()});
    REQUIRE(result.exitCode == 0);
  }
  for (const char* file : {"normals.ply", "errors.md"}) {
    INFO(file);
    const std::string one = pcflow::test::readFile(work / "out/t1" / file);
    CHECK(!one.empty());
    CHECK(one == pcflow::test::readFile(work / "out/t2" / file));
  }
}

TEST_CASE("progress json emits one JSON event per line for host applications", "[cli]") {
  pcflow::test::TempDir work;
  const auto result = runCli({"run", kDemo, "--no-cache", "--progress", "json", "--quiet"}, {.cwd = work.path()});
  REQUIRE(result.exitCode == 0);
  std::istringstream lines(result.err);
  std::string line;
  std::map<std::string, int> events;
  while (std::getline(lines, line)) {
    const auto event = nlohmann::json::parse(line);  // throws on a non-JSON line
    ++events[event.at("event").get<std::string>()];
  }
  CHECK(events["run_started"] == 1);
  CHECK(events["node_started"] == 8);
  CHECK(events["node_finished"] == 8);
  CHECK(events["run_finished"] == 1);
  CHECK(result.out.empty());
}

TEST_CASE("exit codes: 2 invalid pipeline or usage, 1 runtime error", "[cli]") {
  pcflow::test::TempDir work;
  SECTION("usage") {
    CHECK(runCli({"run"}).exitCode == 2);
    CHECK(runCli({"frobnicate"}).exitCode == 2);
    CHECK(runCli({"run", kDemo, "--progress", "loud"}).exitCode == 2);
  }
  SECTION("an invalid pipeline reports file:line:column and runs nothing") {
    pcflow::test::writeFile(work / "bad.yaml", "pcflow: 1\nnodes:\n  knn: { type: KNN, params: { kk: 3 } }\n");
    const auto result = runCli({"run", (work / "bad.yaml").string(), "--no-cache"}, {.cwd = work.path()});
    CHECK(result.exitCode == 2);
    CHECK_THAT(result.err, Catch::Contains("bad.yaml:3:31: error: node type KNN has no parameter 'kk'"));
    CHECK_THAT(result.err, Catch::Contains("did you mean \"k\"?"));
    CHECK_THAT(result.err, Catch::Contains("needs input 'points'"));
  }
  SECTION("a node failing at run time") {
    const auto result = runCli({"run", kDemo, "--no-cache", "--set", "n=10", "--progress", "none"}, {.cwd = work.path()});
    CHECK(result.exitCode == 1);
    CHECK_THAT(result.err, Catch::Contains("node 'knn' (KNN)"));
    CHECK_THAT(result.err, Catch::Contains("k = 16"));
    CHECK_FALSE(std::filesystem::exists(work / "out/demo/normals.ply"));
  }
}

TEST_CASE("Ctrl-C cancels cleanly: exit 130, no output under its final name", "[cli]") {
  pcflow::test::TempDir work;
  // 2 million points keep KNN busy for a while on any machine
  const auto result = runCli({"run", kDemo, "--no-cache", "--set", "n=2000000", "--progress", "json"},
                             {.cwd = work.path(), .interruptWhenErrorContains = R"("event":"node_started","node":"knn")"});
  INFO(result.err);
  CHECK(result.exitCode == 130);
  CHECK_THAT(result.err, Catch::Contains("interrupted"));
  CHECK_FALSE(std::filesystem::exists(work / "out/demo/normals.ply"));
  CHECK_FALSE(std::filesystem::exists(work / "out/demo/errors.md"));
}

namespace {

// A sampled cloud saved as XYZ under a relative path; XYZ drops Sample's
// ground-truth columns, which WritePoints warns about.
const char* kSaveRelative = R"(pcflow: 1
nodes:
  sample: { type: Sample, params: { shape: sphere, n: 200, seed: 1 } }
  save: { type: WritePoints, in: { points: sample }, params: { path: out/points.xyz } }
)";

}  // namespace

TEST_CASE("a cached sink run from another folder writes its file there", "[cli]") {
  pcflow::test::TempDir work;
  std::filesystem::create_directories(work / "A");
  std::filesystem::create_directories(work / "B");
  pcflow::test::writeFile(work / "p.yaml", kSaveRelative);
  const std::vector<std::string> run{"run", (work / "p.yaml").string(), "--cache-dir", (work / "cache").string(), "--explain"};
  REQUIRE(runCli(run, {.cwd = work / "A"}).exitCode == 0);
  REQUIRE(std::filesystem::exists(work / "A/out/points.xyz"));

  const auto fromB = runCli(run, {.cwd = work / "B"});
  INFO(fromB.out << fromB.err);
  REQUIRE(fromB.exitCode == 0);
  CHECK(explainOutcomes(fromB.out).at("sample") == "hit (disk)");
  CHECK(explainOutcomes(fromB.out).at("save") == "miss");
  CHECK(pcflow::test::readFile(work / "B/out/points.xyz") == pcflow::test::readFile(work / "A/out/points.xyz"));

  CHECK(explainOutcomes(runCli(run, {.cwd = work / "A"}).out).at("save") == "hit (disk)");
}

TEST_CASE("a rerun served from the cache shows the warnings of the first run, marked cached", "[cli]") {
  pcflow::test::TempDir work;
  pcflow::test::writeFile(work / "p.yaml", kSaveRelative);
  const std::vector<std::string> run{"run", "p.yaml", "--cache-dir", (work / "cache").string()};
  const std::string warning = "warning: save: XYZ keeps positions and normals only";
  const auto first = runCli(run, {.cwd = work.path()});
  REQUIRE(first.exitCode == 0);
  CHECK_THAT(first.err, Catch::Contains(warning));
  for (const char* progress : {"auto", "none"}) {
    INFO(progress);
    auto rerun = run;
    rerun.insert(rerun.end(), {"--progress", progress});
    const auto cached = runCli(rerun, {.cwd = work.path()});
    REQUIRE(cached.exitCode == 0);
    CHECK_THAT(cached.err, Catch::Contains("warning: save: (cached) XYZ keeps positions and normals only"));
  }
}

TEST_CASE("Ctrl-C during a long serial node stops it within half a second", "[cli]") {
  pcflow::test::TempDir work;
  // Each node runs for seconds at these sizes on two cores (OrientNormals'
  // tree, CurvatureEstimator's ball search with no neighbors wired), and is
  // interrupted as it starts. Radius 0.0094: about 20 torus points a ball.
  const std::map<std::string, std::string> pipelines = {
      {"orient",
       "pcflow: 1\nnodes:\n"
       "  sample: { type: Sample, params: { shape: torus, n: 600000, seed: 1 } }\n"
       "  knn: { type: KNN, in: { points: sample }, params: { k: 16 } }\n"
       "  pca: { type: PCAFrame, in: { points: sample, neighbors: knn } }\n"
       "  orient: { type: OrientNormals, in: { points: pca.points, neighbors: knn }, params: { method: mst } }\n"},
      {"curvature",
       "pcflow: 1\nnodes:\n"
       "  sample: { type: Sample, params: { shape: torus, n: 1000000, seed: 1 } }\n"
       "  curvature: { type: CurvatureEstimator, in: { points: sample }, params: { method: PCA, radius: 0.0094 } }\n"}};
  for (const auto& [node, text] : pipelines) {
    INFO(node);
    pcflow::test::writeFile(work / (node + ".yaml"), text);
    const auto result =
        runCli({"run", (work / (node + ".yaml")).string(), "--no-cache", "--progress", "json"},
               {.cwd = work.path(), .interruptWhenErrorContains = R"("event":"node_started","node":")" + node + "\""});
    INFO(result.err);
    CHECK(result.exitCode == 130);
    REQUIRE(result.exitAfterInterrupt);
    CHECK(result.exitAfterInterrupt->count() < 500);
  }
}

TEST_CASE("pcflow run prints the lengths each node resolved, on a cache hit too", "[cli]") {
  // pipelines/denoise.yaml's promise: the spacing and the lengths its
  // defaults resolved to, without --explain
  pcflow::test::TempDir work;
  const std::string cache = (work / "cache").string();
  const std::vector<std::string> args{"run", std::string(PCFLOW_SOURCE_DIR) + "/pipelines/denoise.yaml", "--cache-dir",
                                      cache, "--set",
                                      "input=" + std::string(PCFLOW_SOURCE_DIR) + "/docs/examples/data/torus.xyz"};
  for (const char* run : {"first", "cached"}) {
    INFO(run);
    const auto result = runCli(args, {.cwd = work.path()});
    INFO(result.err);
    REQUIRE(result.exitCode == 0);
    CHECK_THAT(result.err, Catch::Matches("(.|\n)*RobustDenoise[^\n]*\n        spacing = [0-9.e-]+; sigma_g = [0-9.e-]+ "
                                          "\\(1 spacing\\); sigma_w = [0-9.e-]+ \\(2 spacing\\)(.|\n)*"));
  }
  CHECK(std::filesystem::exists(work / "out/denoise/denoised.ply"));
}

TEST_CASE("pcflow run prints a table no node reads, as it prints the tables sinks read", "[cli]") {
  // docs/cli.md: a Compare with no WriteTable after it still shows its table
  pcflow::test::TempDir work;
  pcflow::test::writeFile(work / "p.yaml", R"(pcflow: 1
nodes:
  torus: { type: Sample, params: { shape: torus, n: 2000, seed: 1 } }
  knn: { type: KNN, in: { points: torus } }
  pca: { type: PCAFrame, in: { points: torus, neighbors: knn } }
  errors: { type: Compare, in: { estimate: pca.points, truth: torus } }
  again: { type: Compare, in: { estimate: pca.points, truth: torus } }
  table: { type: WriteTable, in: { table: again }, params: { path: again.md } }
)");
  const auto run = runCli({"run", (work / "p.yaml").string(), "--no-cache", "--progress", "none"}, {.cwd = work.path()});
  INFO(run.err);
  REQUIRE(run.exitCode == 0);
  CHECK_THAT(run.out, Catch::Contains("errors (Compare):") && Catch::Contains("again (Compare):"));
  CHECK(run.out.find("| normal | rms_angle_deg |") != run.out.rfind("| normal | rms_angle_deg |"));
  const auto quiet = runCli({"run", (work / "p.yaml").string(), "--no-cache", "--progress", "none", "-q"},
                            {.cwd = work.path()});
  REQUIRE(quiet.exitCode == 0);
  CHECK(quiet.out.find("(Compare)") == std::string::npos);
}
