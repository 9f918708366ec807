#include "pcflow/runtime/file_digests.hpp"

#include <sys/stat.h>
#include <time.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <vector>

#include "pcflow/geometry/io/atomic_file.hpp"
#include "pcflow/runtime/store_file.hpp"
#include "pcflow/graph/path_identity.hpp"

namespace pcflow {
namespace {

std::int64_t nanoseconds(const timespec& time) {
  return static_cast<std::int64_t>(time.tv_sec) * 1'000'000'000 + time.tv_nsec;
}

// The clock file timestamps come from: Linux stamps files with the coarse
// real-time clock, which can lag the precise one by a tick. Against the
// precise clock a file modified just after being hashed could look older
// than the hash; against this one it never does.
std::int64_t fileSystemNow() {
  timespec now{};
  ::clock_gettime(CLOCK_REALTIME_COARSE, &now);
  return nanoseconds(now);
}

}  // namespace

bool FileDigests::Remembered::trustedFor(const Stat& now) const {
  return stat == now && std::max(stat.mtimeNanoseconds, stat.ctimeNanoseconds) < hashedAtNanoseconds;
}

FileDigests::FileDigests(std::filesystem::path store) : store_(std::move(store)) {
  if (store_.empty() || !isStoreFile(store_, kStoreTextMaxBytes)) return;  // saving replaces it
  std::ifstream in(store_);
  std::string line;
  // one entry per line: digest size mtime ctime inode hashed-at path (the
  // path last: it may hold spaces)
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    std::string hex;
    Remembered entry;
    if (!(fields >> hex >> entry.stat.size >> entry.stat.mtimeNanoseconds >> entry.stat.ctimeNanoseconds >>
          entry.stat.inode >> entry.hashedAtNanoseconds))
      continue;
    std::string path;
    std::getline(fields >> std::ws, path);
    try {
      entry.digest = Digest::fromHex(hex);
    } catch (const std::invalid_argument&) {
      continue;  // a damaged line is forgotten, never trusted
    }
    entries_[path] = entry;
  }
}

std::optional<Digest> FileDigests::of(const std::filesystem::path& file) {
  const std::string path = absoluteNormalPath(file).string();
  const std::int64_t hashedAt = fileSystemNow();  // before the stat: any later edit is at least this new
  struct stat info {};
  if (::stat(path.c_str(), &info) != 0 || !S_ISREG(info.st_mode)) return std::nullopt;
  const Stat stat{static_cast<std::uintmax_t>(info.st_size), nanoseconds(info.st_mtim), nanoseconds(info.st_ctim),
                  static_cast<std::uint64_t>(info.st_ino)};
  {
    std::lock_guard lock(mutex_);
    auto found = entries_.find(path);
    if (found != entries_.end() && found->second.trustedFor(stat)) return found->second.digest;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  Hasher hasher;
  std::vector<char> buffer(1 << 20);
  while (in) {
    in.read(buffer.data(), static_cast<std::streamsize>(buffer.size()));
    hasher.raw(buffer.data(), static_cast<std::size_t>(in.gcount()));
  }
  const Digest digest = hasher.finish();
  std::lock_guard lock(mutex_);
  entries_[path] = {stat, digest, hashedAt};
  changed_ = true;
  return digest;
}

void FileDigests::save() const {
  std::lock_guard lock(mutex_);
  if (store_.empty() || !changed_) return;
  AtomicFile out(store_, SpecialTarget::replace);
  for (const auto& [path, entry] : entries_)
    out.stream() << entry.digest.hex() << ' ' << entry.stat.size << ' ' << entry.stat.mtimeNanoseconds << ' '
                 << entry.stat.ctimeNanoseconds << ' ' << entry.stat.inode << ' ' << entry.hashedAtNanoseconds << ' '
                 << path << '\n';
  out.commit();
}

}  // namespace pcflow
