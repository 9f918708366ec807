// Bad input through the whole stack: each case exits non-zero (2 when the
// pipeline is invalid) with a message naming the file and where, and leaves
// no output file under its final name.
#include <catch2/catch.hpp>

#include <fstream>

#include "support/cli.hpp"
#include "support/test_nodes.hpp"

using pcflow::test::runCli;
using pcflow::test::writeFile;

namespace {

// ReadPoints(input) -> KNN(k) -> PCAFrame -> WritePoints(out/result.ply)
std::string readPipeline(const std::string& input, int k = 4, const std::string& extra = "") {
  return "pcflow: 1\nnodes:\n"
         "  raw: { type: ReadPoints, params: { path: \"" + input + "\"" + extra + " } }\n"
         "  knn: { type: KNN, in: { points: raw }, params: { k: " + std::to_string(k) + " } }\n"
         "  pca: { type: PCAFrame, in: { points: raw, neighbors: knn } }\n"
         "  save: { type: WritePoints, in: { points: pca.points }, params: { path: out/result.ply } }\n";
}

std::string asciiPly(const std::string& body, int count, const std::string& properties = "property float x\nproperty float y\nproperty float z\n") {
  return "ply\nformat ascii 1.0\nelement vertex " + std::to_string(count) + "\n" + properties + "end_header\n" + body;
}

std::string gridRows(int count, const char* nanAt = nullptr, int nanRow = -1) {
  std::string rows;
  for (int i = 0; i < count; ++i)
    rows += (i == nanRow ? std::string(nanAt) : std::to_string(i % 5) + " " + std::to_string(i / 5) + " 0") + "\n";
  return rows;
}

struct Case {
  pcflow::test::TempDir work;
  pcflow::test::CliResult run(const std::string& pipeline) {
    writeFile(work / "p.yaml", pipeline);
    return runCli({"run", (work / "p.yaml").string(), "--no-cache", "--progress", "none"}, {.cwd = work.path()});
  }
  bool wroteNothing() const { return !std::filesystem::exists(work / "out/result.ply"); }
};

}  // namespace

TEST_CASE("bad input: malformed YAML", "[cli][bad_input]") {
  Case c;
  const auto result = c.run("pcflow: 1\nnodes:\n  raw: { type: ReadPoints, params: { path: x.ply }\n");
  CHECK(result.exitCode == 2);
  CHECK_THAT(result.err, Catch::Contains("p.yaml:4:1: error: invalid YAML"));
  CHECK(c.wroteNothing());
}

TEST_CASE("bad input: a missing input file is reported before anything runs", "[cli][bad_input]") {
  Case c;
  const auto result = c.run(readPipeline("missing.xyz"));
  CHECK(result.exitCode == 2);
  CHECK_THAT(result.err, Catch::Contains("p.yaml:3:44: error: parameter 'path' of node 'raw': input file 'missing.xyz' does not exist"));
  CHECK(c.wroteNothing());
}

TEST_CASE("bad input: a truncated binary PLY", "[cli][bad_input]") {
  Case c;
  std::string ply = "ply\nformat binary_little_endian 1.0\nelement vertex 100\nproperty float x\nproperty float y\nproperty float z\nend_header\n";
  ply += std::string(12 * 40, '\0');  // 40 of the 100 vertices
  writeFile(c.work / "cut.ply", ply);
  const auto result = c.run(readPipeline("cut.ply"));
  CHECK(result.exitCode == 1);
  CHECK_THAT(result.err, Catch::Contains("cut.ply"));
  CHECK_THAT(result.err, Catch::Contains("100"));
  CHECK(c.wroteNothing());
}

TEST_CASE("bad input: a PLY whose element count disagrees with its data", "[cli][bad_input]") {
  Case c;
  writeFile(c.work / "short.ply", asciiPly(gridRows(20), 25));
  const auto result = c.run(readPipeline("short.ply"));
  CHECK(result.exitCode == 1);
  CHECK_THAT(result.err, Catch::Contains("short.ply"));
  CHECK_THAT(result.err, Catch::Contains("25"));
  CHECK(c.wroteNothing());
}

TEST_CASE("bad input: a PLY header with an unknown property type", "[cli][bad_input]") {
  Case c;
  writeFile(c.work / "odd.ply", asciiPly(gridRows(20), 20, "property flt x\nproperty float y\nproperty float z\n"));
  const auto result = c.run(readPipeline("odd.ply"));
  CHECK(result.exitCode != 0);
  CHECK_THAT(result.err, Catch::Contains("odd.ply:4"));
  CHECK_THAT(result.err, Catch::Contains("flt"));
  CHECK(c.wroteNothing());
}

TEST_CASE("bad input: NaN coordinates are rejected with the first index, or dropped on request", "[cli][bad_input]") {
  Case c;
  writeFile(c.work / "nan.xyz", gridRows(30, "nan 1 2", 7) + gridRows(1, "1 inf 0", 0));
  const auto rejected = c.run(readPipeline("nan.xyz"));
  CHECK(rejected.exitCode == 1);
  CHECK_THAT(rejected.err, Catch::Contains("nan.xyz"));
  CHECK_THAT(rejected.err, Catch::Contains("7"));
  CHECK_THAT(rejected.err, Catch::Contains("drop_invalid"));
  CHECK(c.wroteNothing());

  const auto dropped = c.run(readPipeline("nan.xyz", 4, ", drop_invalid: true"));
  INFO(dropped.err);
  CHECK(dropped.exitCode == 0);
  CHECK_THAT(dropped.err, Catch::Contains("warning: raw: dropped 2 points"));
  CHECK_FALSE(c.wroteNothing());
}

TEST_CASE("bad input: an empty cloud", "[cli][bad_input]") {
  Case c;
  writeFile(c.work / "empty.ply", asciiPly("", 0));
  const auto result = c.run(readPipeline("empty.ply"));
  CHECK(result.exitCode == 1);
  CHECK_THAT(result.err, Catch::Contains("'empty.ply' holds no points"));
  CHECK(c.wroteNothing());
}

TEST_CASE("bad input: k not smaller than the number of points", "[cli][bad_input]") {
  Case c;
  writeFile(c.work / "few.xyz", gridRows(8));
  const auto result = c.run(readPipeline("few.xyz", 8));
  CHECK(result.exitCode == 1);
  CHECK_THAT(result.err, Catch::Contains("node 'knn' (KNN)"));
  CHECK_THAT(result.err, Catch::Contains("k = 8"));
  CHECK(c.wroteNothing());
}

TEST_CASE("bad input: an unwritable output path is reported before anything runs", "[cli][bad_input]") {
  Case c;
  writeFile(c.work / "ok.xyz", gridRows(20));
  std::string pipeline = readPipeline("ok.xyz");
  // a regular file where a folder should be: unwritable for every user, root included
  pipeline.replace(pipeline.find("out/result.ply"), 14, "ok.xyz/result.ply");
  const auto result = c.run(pipeline);
  CHECK(result.exitCode == 2);
  CHECK_THAT(result.err, Catch::Contains("p.yaml:6:"));
  CHECK_THAT(result.err, Catch::Contains("cannot write 'ok.xyz/result.ply'"));
}
