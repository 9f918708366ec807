// runtime/file_digests.cpp: the stat cache serves a remembered digest only
// while every stat field matches and the entry is not racy; an in-place edit
// with its mtime restored is seen.
#include <catch2/catch.hpp>

#include <sys/stat.h>
#include <time.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <thread>

#include "pcflow/graph/path_identity.hpp"
#include "pcflow/runtime/file_digests.hpp"
#include "support/files.hpp"

using namespace pcflow;
namespace fs = std::filesystem;

namespace {

struct FileStat {
  std::uintmax_t size = 0;
  std::int64_t mtime = 0, ctime = 0;  // nanoseconds
  std::uint64_t inode = 0;
};

std::int64_t nanoseconds(const timespec& time) { return static_cast<std::int64_t>(time.tv_sec) * 1'000'000'000 + time.tv_nsec; }

FileStat statOf(const fs::path& file) {
  struct stat info {};
  REQUIRE(::stat(file.c_str(), &info) == 0);
  return {static_cast<std::uintmax_t>(info.st_size), nanoseconds(info.st_mtim), nanoseconds(info.st_ctim),
          static_cast<std::uint64_t>(info.st_ino)};
}

// A store holding one entry, in FileDigests' line format:
// digest size mtime ctime inode hashed-at path.
void remember(const fs::path& store, const fs::path& file, const Digest& digest, const FileStat& stat,
              std::int64_t hashedAt) {
  test::writeFile(store, digest.hex() + " " + std::to_string(stat.size) + " " + std::to_string(stat.mtime) + " " +
                             std::to_string(stat.ctime) + " " + std::to_string(stat.inode) + " " +
                             std::to_string(hashedAt) + " " + absoluteNormalPath(file).string() + "\n");
}

Digest digestOfText(const std::string& text) { return digestOf(text.data(), text.size()); }

// Waits until the clock file timestamps come from has passed `time`, so an
// entry hashed from now on is not racy.
void waitPast(std::int64_t time) {
  for (;;) {
    timespec now{};
    ::clock_gettime(CLOCK_REALTIME_COARSE, &now);
    if (nanoseconds(now) > time) return;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
}

}  // namespace

TEST_CASE("file digests: an entry is trusted only while size, mtime, ctime and inode all match", "[runtime]") {
  test::TempDir folder;
  const fs::path file = folder / "data.txt", store = folder / "file-digests.txt";
  test::writeFile(file, "current content");
  const Digest current = digestOfText("current content");
  const Digest stale = digestOfText("what the file held when it was hashed");
  const FileStat now = statOf(file);
  const std::int64_t hashedLater = std::max(now.mtime, now.ctime) + 1;
  // what a fresh stat cache loading that one entry gives for the file
  auto served = [&](const FileStat& remembered, std::int64_t hashedAt) {
    remember(store, file, stale, remembered, hashedAt);
    return FileDigests(store).of(file);
  };
  CHECK(served(now, hashedLater) == stale);  // every field matches: served without reading the file

  FileStat changed = now;
  SECTION("size") { changed.size += 1; }
  SECTION("mtime") { changed.mtime -= 1; }
  SECTION("ctime") { changed.ctime -= 1; }
  SECTION("inode") { changed.inode += 1; }
  CHECK(served(changed, hashedLater) == current);
}

TEST_CASE("file digests: an entry hashed no later than the file's last change is hashed again (racy git)", "[runtime]") {
  test::TempDir folder;
  const fs::path file = folder / "data.txt", store = folder / "file-digests.txt";
  test::writeFile(file, "current content");
  const FileStat now = statOf(file);
  // hashed in the tick of its last change: an edit later in that tick
  // would leave every stat field as it is
  remember(store, file, digestOfText("stale"), now, std::max(now.mtime, now.ctime));
  CHECK(FileDigests(store).of(file) == digestOfText("current content"));
}

TEST_CASE("file digests: an in-place edit of the same size with its mtime restored is seen", "[runtime]") {
  test::TempDir folder;
  const fs::path file = folder / "data.txt", store = folder / "file-digests.txt";
  test::writeFile(file, "before");
  const auto old = fs::last_write_time(file) - std::chrono::hours(1);
  fs::last_write_time(file, old);
  waitPast(statOf(file).ctime);
  {
    FileDigests first(store);
    CHECK(first.of(file) == digestOfText("before"));
    first.save();
  }
  const std::uint64_t inode = statOf(file).inode;
  {
    std::fstream edit(file, std::ios::in | std::ios::out | std::ios::binary);  // in place: the same inode
    edit << "after!";
  }
  fs::last_write_time(file, old);  // `touch -r`: size, mtime and inode as they were
  REQUIRE(statOf(file).inode == inode);
  CHECK(FileDigests(store).of(file) == digestOfText("after!"));
}
