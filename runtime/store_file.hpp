// What the cache folder's own files must be before pcflow opens them: a user
// or another program may have put anything there. Opening a FIFO waits for a
// writer forever, and /dev/zero or a huge file never ends.
#pragma once
#include <cstdint>
#include <filesystem>
#include <limits>

namespace pcflow {

// A regular file (symlinks followed) of at most maxBytes.
inline bool isStoreFile(const std::filesystem::path& path,
                        std::uintmax_t maxBytes = std::numeric_limits<std::uintmax_t>::max()) {
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error)) return false;
  const auto size = std::filesystem::file_size(path, error);
  return !error && size <= maxBytes;
}

// The bound for the store's text files (the stat cache, run records): far
// above what they hold, far below what would hurt to read.
inline constexpr std::uintmax_t kStoreTextMaxBytes = 64u << 20;

}  // namespace pcflow
