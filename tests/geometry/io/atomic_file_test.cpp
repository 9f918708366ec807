// AtomicFile: the final name holds either its old content or the complete
// new content, never a partial file, and no temp file is left behind.
#include <catch2/catch.hpp>

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <ostream>
#include <stdexcept>

#include "geometry/io/io_test_util.hpp"
#include "pcflow/geometry/io/atomic_file.hpp"

using namespace pcflow;
using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;
using pcflow::test::formatErrorOf;
using pcflow::test::readFile;
using pcflow::test::TempDir;
using pcflow::test::writeFile;

TEST_CASE("AtomicFile::commit makes the file appear with its content", "[io]") {
  TempDir dir;
  const auto file = dir / "out.ply";
  AtomicFile output(file);
  // Until commit the bytes live in a hidden temp file in the same folder.
  CHECK(output.tempPath().parent_path() == dir.path());
  CHECK_THAT(output.tempPath().filename().string(),
             StartsWith(".out.ply.tmp-" + std::to_string(::getpid()) + "-"));
  output.stream() << "hello ";
  output.stream() << std::string(200000, 'x');  // more than the stream's buffer
  CHECK_FALSE(std::filesystem::exists(file));
  output.commit();
  CHECK(readFile(file) == "hello " + std::string(200000, 'x'));
  CHECK(dir.entries() == std::vector<std::string>{"out.ply"});  // the temp file was renamed
}

TEST_CASE("AtomicFile destroyed without commit leaves no file at all", "[io]") {
  TempDir dir;
  {
    AtomicFile output(dir / "out.xyz");
    output.stream() << "1 2 3\n";
    output.stream().flush();  // the bytes reach the temp file ...
    CHECK(std::filesystem::exists(output.tempPath()));
  }  // ... which the destructor removes
  CHECK(dir.entries().empty());
}

TEST_CASE("an exception between open and commit leaves the older file untouched", "[io]") {
  TempDir dir;
  const auto file = dir / "result.ply";
  writeFile(file, "old content");
  try {
    AtomicFile output(file);
    output.stream() << "new, half written";
    output.stream().flush();
    throw std::runtime_error("cancelled");
  } catch (const std::runtime_error&) {
  }
  CHECK(readFile(file) == "old content");
  CHECK(dir.entries() == std::vector<std::string>{"result.ply"});
}

TEST_CASE("AtomicFile reports folders it cannot write into", "[io]") {
  TempDir dir;
  SECTION("a folder that does not exist") {
    const auto file = dir / "no" / "such" / "out.ply";
    const FormatError error = formatErrorOf([&] { AtomicFile output(file); });
    CHECK(error.file() == file.string());
    CHECK_THAT(error.what(), Contains("cannot write '" + file.string() + "'"));
    CHECK_THAT(error.what(), Contains("does not exist"));
  }
  SECTION("a 'folder' that is a file") {
    writeFile(dir / "plain", "x");
    const auto file = dir / "plain" / "out.ply";
    CHECK_THAT(formatErrorOf([&] { AtomicFile output(file); }).what(), Contains("is not a folder"));
  }
  SECTION("a final path that is a folder") {
    std::filesystem::create_directory(dir / "taken.ply");
    CHECK_THAT(formatErrorOf([&] { AtomicFile output(dir / "taken.ply"); }).what(),
               Contains("it is a folder"));
  }
  SECTION("a folder without write permission") {
    // Root ignores permission bits, so as root use /sys, which refuses new
    // files to everyone.
    std::filesystem::path folder = dir / "readonly";
    if (::geteuid() == 0) {
      folder = "/sys";
    } else {
      std::filesystem::create_directory(folder);
      std::filesystem::permissions(folder, std::filesystem::perms::owner_read |
                                               std::filesystem::perms::owner_exec);
    }
    if (!std::filesystem::is_directory(folder)) {
      WARN("no unwritable folder to test with");
      return;
    }
    const auto file = folder / "out.ply";
    const FormatError error = formatErrorOf([&] { AtomicFile output(file); });
    CHECK_THAT(error.what(), Contains("cannot write '" + file.string() + "'"));
    CHECK_THAT(error.what(), Contains("is not writable"));
  }
}

TEST_CASE("a failing commit throws, keeps the old name free and removes the temp file", "[io]") {
  // The final name becomes a non-empty folder after the AtomicFile opened:
  // rename() then fails, as it would on any late failure.
  TempDir dir;
  const auto file = dir / "late.ply";
  AtomicFile output(file);
  output.stream() << "data";
  std::filesystem::create_directories(file / "inside");
  const FormatError error = formatErrorOf([&] { output.commit(); });
  CHECK_THAT(error.what(), Contains("cannot write '" + file.string() + "'"));
  CHECK_FALSE(std::filesystem::exists(output.tempPath()));
}

TEST_CASE("AtomicFile writes through a symbolic link: the target changes, the link stays", "[io]") {
  TempDir dir;
  writeFile(dir / "target.ply", "old");
  std::filesystem::create_directory(dir / "links");
  std::filesystem::create_symlink("../target.ply", dir / "links" / "out.ply");
  AtomicFile output(dir / "links" / "out.ply");
  output.stream() << "new";
  output.commit();
  CHECK(std::filesystem::is_symlink(dir / "links" / "out.ply"));
  CHECK(readFile(dir / "target.ply") == "new");
  CHECK(readFile(dir / "links" / "out.ply") == "new");
  auto entries = dir.entries();
  std::sort(entries.begin(), entries.end());
  CHECK(entries == std::vector<std::string>{"links", "target.ply"});
  // a dangling link gets its target created
  std::filesystem::create_symlink("fresh.ply", dir / "dangling.ply");
  AtomicFile fresh(dir / "dangling.ply");
  fresh.stream() << "x";
  fresh.commit();
  CHECK(std::filesystem::is_symlink(dir / "dangling.ply"));
  CHECK(readFile(dir / "fresh.ply") == "x");
}

TEST_CASE("AtomicFile refuses a FIFO (or device) target instead of replacing it", "[io]") {
  TempDir dir;
  const auto fifo = dir / "pipe.ply";
  REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
  CHECK_THAT(formatErrorOf([&] { AtomicFile output(fifo); }).what(), Contains("not a regular file"));
  CHECK(std::filesystem::is_fifo(fifo));
  CHECK(dir.entries() == std::vector<std::string>{"pipe.ply"});
  CHECK_THAT(formatErrorOf([&] { AtomicFile output("/dev/null"); }).what(), Contains("not a regular file"));
  CHECK(std::filesystem::is_character_file("/dev/null"));
}

TEST_CASE("AtomicFile keeps an existing file's permissions", "[io]") {
  TempDir dir;
  const auto file = dir / "private.ply";
  writeFile(file, "old");
  std::filesystem::permissions(file, std::filesystem::perms::owner_read | std::filesystem::perms::owner_write);
  AtomicFile output(file);
  output.stream() << "new";
  output.commit();
  CHECK(readFile(file) == "new");
  CHECK(std::filesystem::status(file).permissions() ==
        (std::filesystem::perms::owner_read | std::filesystem::perms::owner_write));
}
