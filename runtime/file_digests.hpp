// Content digests of files, remembered by (path, size, mtime, ctime, inode)
// so an unchanged file is hashed once, not on every run (Bazel's stat cache).
// An edit keeps none of them by accident: `touch -r` can restore the mtime,
// but never the ctime. Git's racy-clean rule guards the edits the clock
// cannot tell apart: an entry whose mtime or ctime is not strictly older
// than the moment the file was hashed may have changed within the same
// timestamp tick, so it is hashed again.
#pragma once
#include <filesystem>
#include <map>
#include <mutex>
#include <optional>

#include "pcflow/graph/digest.hpp"

namespace pcflow {

class FileDigests {
 public:
  // `store` is where the remembered digests persist between runs; empty:
  // in memory only.
  explicit FileDigests(std::filesystem::path store = {});

  // The file's content digest, or nullopt when it cannot be read.
  std::optional<Digest> of(const std::filesystem::path& file);
  // Writes the remembered digests back to the store (atomically).
  void save() const;

 private:
  struct Stat {
    std::uintmax_t size = 0;
    std::int64_t mtimeNanoseconds = 0;
    std::int64_t ctimeNanoseconds = 0;
    std::uint64_t inode = 0;
    bool operator==(const Stat&) const = default;
  };
  struct Remembered {
    Stat stat;
    Digest digest;
    std::int64_t hashedAtNanoseconds = 0;  // the file-system clock before the file was read
    bool trustedFor(const Stat& now) const;
  };
  std::filesystem::path store_;
  mutable std::mutex mutex_;
  std::map<std::string, Remembered> entries_;
  bool changed_ = false;
};

}  // namespace pcflow
