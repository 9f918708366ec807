// A hostile user through the whole stack: one file spelled through symbolic
// links, an input that is a FIFO, Ctrl-C in the middle of writing a large
// output.
#include <catch2/catch.hpp>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <thread>

#include "support/cli.hpp"

using pcflow::test::runCli;
using pcflow::test::TempDir;
using pcflow::test::writeFile;

namespace fs = std::filesystem;

namespace {

const char* kSphere = "  s: { type: Sample, params: { shape: sphere, n: 100, seed: 1 } }\n";

std::string twoWriters(const std::string& first, const std::string& second) {
  return std::string("pcflow: 1\nnodes:\n") + kSphere + "  a: { type: WritePoints, in: { points: s }, params: { path: " +
         first + " } }\n  b: { type: WritePoints, in: { points: s }, params: { path: " + second + " } }\n";
}

pcflow::test::CliResult validate(const TempDir& work, const std::string& pipeline) {
  writeFile(work / "p.yaml", pipeline);
  return runCli({"validate", (work / "p.yaml").string()}, {.cwd = work.path()});
}

}  // namespace

TEST_CASE("two writers of one file through a linked folder are rejected at load", "[cli]") {
  TempDir work;
  fs::create_directories(work / "out");
  fs::create_directories(work / "deep/dir");
  fs::create_symlink("out", work / "link");
  fs::create_symlink("deep/dir", work / "sub");
  SECTION("link/x.ply is out/x.ply") {
    const auto result = validate(work, twoWriters("out/x.ply", "link/x.ply"));
    INFO(result.err);
    CHECK(result.exitCode == 2);
    CHECK_THAT(result.err, Catch::Contains("also writes"));
  }
  SECTION("sub/../x.ply is deep/x.ply, where the system goes, not ./x.ply") {
    const auto result = validate(work, twoWriters("deep/x.ply", "sub/../x.ply"));
    INFO(result.err);
    CHECK(result.exitCode == 2);
    CHECK_THAT(result.err, Catch::Contains("also writes"));
    CHECK(validate(work, twoWriters("x.ply", "sub/../x.ply")).exitCode == 0);
  }
  SECTION("a link as the name itself writes its target: the same file") {
    writeFile(work / "out/target.ply", "");
    fs::create_symlink("target.ply", work / "out/named.ply");
    const auto result = validate(work, twoWriters("out/target.ply", "out/named.ply"));
    CHECK(result.exitCode == 2);
    CHECK_THAT(result.err, Catch::Contains("also writes"));
  }
}

TEST_CASE("reading, through a link, a file another node writes is rejected at load", "[cli]") {
  TempDir work;
  writeFile(work / "in.xyz", "0 0 0\n1 0 0\n0 1 0\n1 1 0\n");
  fs::create_symlink("in.xyz", work / "alias.xyz");
  const std::string pipeline =
      "pcflow: 1\nnodes:\n"
      "  read: { type: ReadPoints, params: { path: alias.xyz } }\n"
      "  save: { type: WritePoints, in: { points: read }, params: { path: in.xyz } }\n";
  const auto result = validate(work, pipeline);
  INFO(result.err);
  CHECK(result.exitCode == 2);
  CHECK_THAT(result.err, Catch::Contains("writes 'in.xyz', the file node 'read' reads"));
  CHECK_THAT(result.err, Catch::Contains("the output would replace its own input"));
}

TEST_CASE("an input that is a FIFO is rejected at load instead of waiting for a writer", "[cli]") {
  TempDir work;
  REQUIRE(::mkfifo((work / "in.ply").c_str(), 0600) == 0);
  writeFile(work / "p.yaml", "pcflow: 1\nnodes:\n  read: { type: ReadPoints, params: { path: in.ply } }\n");
  // Should pcflow open the FIFO, it would wait forever for a writer: this
  // one comes after 10 s, so that such a failure ends.
  std::atomic<bool> done{false};
  std::thread unblock([&] {
    const auto start = std::chrono::steady_clock::now();
    while (!done && std::chrono::steady_clock::now() - start < std::chrono::seconds(60)) {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
      if (std::chrono::steady_clock::now() - start < std::chrono::seconds(10)) continue;
      const int writer = ::open((work / "in.ply").c_str(), O_WRONLY | O_NONBLOCK);  // fails until a reader waits
      if (writer >= 0) ::close(writer);
    }
  });
  const auto started = std::chrono::steady_clock::now();
  const auto result = runCli({"validate", (work / "p.yaml").string()}, {.cwd = work.path()});
  const auto took = std::chrono::steady_clock::now() - started;
  done = true;
  unblock.join();
  INFO(result.err);
  CHECK(result.exitCode == 2);
  CHECK_THAT(result.err, Catch::Contains("'in.ply' is not a regular file"));
  CHECK(took < std::chrono::seconds(10));
}

TEST_CASE("Ctrl-C while a large file is written stops the write and leaves no file", "[cli]") {
  TempDir work;
  // 10^6 points with Sample's ground-truth columns: about 250 MB of ascii
  // PLY, seconds of writing on any machine
  writeFile(work / "p.yaml",
            "pcflow: 1\nnodes:\n"
            "  s: { type: Sample, params: { shape: sphere, n: 1000000, seed: 1 } }\n"
            "  save: { type: WritePoints, in: { points: s }, params: { path: out/big.ply, format: ply_ascii } }\n");
  const auto result = runCli({"run", (work / "p.yaml").string(), "--no-cache", "--progress", "json"},
                             {.cwd = work.path(), .interruptWhenErrorContains = R"("event":"node_started","node":"save")"});
  INFO(result.err);
  CHECK(result.exitCode == 130);
  REQUIRE(result.exitAfterInterrupt);
  CHECK(result.exitAfterInterrupt->count() < 1000);
  CHECK_FALSE(fs::exists(work / "out/big.ply"));
  CHECK((!fs::exists(work / "out") || fs::is_empty(work / "out")));  // no temp file either
}

TEST_CASE("an output path ending in a slash is rejected at load, before anything runs", "[cli]") {
  TempDir work;
  for (const std::string path : {"out/new/", "out/.", "out/new/.."}) {
    INFO(path);
    const auto result = validate(work, twoWriters("a.ply", path));
    CHECK(result.exitCode == 2);
    CHECK_THAT(result.err, Catch::Contains("is a folder"));
  }
  CHECK_FALSE(fs::exists(work / "out"));
}
