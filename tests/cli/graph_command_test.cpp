// pcflow graph --format svg|png through Graphviz, and --explain colouring
// the nodes by the last run.
#include <catch2/catch.hpp>

#include <unistd.h>

#include "support/cli.hpp"
#include "support/data.hpp"
#include "support/test_nodes.hpp"

using pcflow::test::runCli;

namespace {

const std::string kDemo = std::string(PCFLOW_SOURCE_DIR) + "/pipelines/demo.yaml";

bool haveGraphviz() { return ::access("/usr/bin/dot", X_OK) == 0 || ::access("/usr/local/bin/dot", X_OK) == 0; }

#define PCFLOW_REQUIRE_GRAPHVIZ()                                                                           \
  if (!haveGraphviz()) {                                                                                    \
    if (std::getenv("PCFLOW_SKIP_EXIT_CODE")) pcflow::test::exitSkipped("needs Graphviz's dot (Debian graphviz)"); \
    WARN("skipped: needs Graphviz's dot (Debian graphviz)");                                                \
    return;                                                                                                 \
  }

}  // namespace

TEST_CASE("pcflow graph renders svg and png with Graphviz", "[cli]") {
  PCFLOW_REQUIRE_GRAPHVIZ();
  pcflow::test::TempDir work;
  const auto svg = runCli({"graph", kDemo, "--format", "svg", "-o", (work / "demo.svg").string()});
  INFO(svg.err);
  REQUIRE(svg.exitCode == 0);
  const std::string text = pcflow::test::readFile(work / "demo.svg");
  CHECK_THAT(text, Catch::Contains("<svg"));
  for (const char* node : {"sample", "knn", "pca", "save"}) CHECK_THAT(text, Catch::Contains(node));
  REQUIRE(runCli({"graph", kDemo, "--format", "png", "-o", (work / "demo.png").string()}).exitCode == 0);
  CHECK(pcflow::test::readFile(work / "demo.png").substr(1, 3) == "PNG");
}

TEST_CASE("pcflow graph --explain colours hits and misses of the last run and shows times", "[cli]") {
  pcflow::test::TempDir work;
  const std::string cache = (work / "cache").string();
  const auto none = runCli({"graph", kDemo, "--explain", "--cache-dir", cache});
  CHECK(none.exitCode == 1);
  CHECK_THAT(none.err, Catch::Contains("run `pcflow run` first"));

  REQUIRE(runCli({"run", kDemo, "--cache-dir", cache, "-q", "--progress", "none"}, {.cwd = work.path()}).exitCode == 0);
  REQUIRE(runCli({"run", kDemo, "--cache-dir", cache, "-q", "--progress", "none", "--set", "knn.k=20"}, {.cwd = work.path()})
              .exitCode == 0);
  const auto dot = runCli({"graph", kDemo, "--explain", "--cache-dir", cache, "--set", "knn.k=20"});
  REQUIRE(dot.exitCode == 0);
  CHECK_THAT(dot.out, Catch::Contains("hit (disk)"));
  CHECK_THAT(dot.out, Catch::Contains("fillcolor=\"#c8e6c9\""));  // sample, noisy: from the cache
  CHECK_THAT(dot.out, Catch::Contains("fillcolor=\"#ffe0b2\""));  // knn and below: computed
  CHECK_THAT(dot.out, Catch::Contains(" s\", fillcolor="));  // each node's time ends its label
  if (haveGraphviz())
    CHECK(runCli({"graph", kDemo, "--explain", "--format", "svg", "--cache-dir", cache, "--set", "knn.k=20"}).exitCode == 0);
}
