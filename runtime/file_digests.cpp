#include "pcflow/runtime/file_digests.hpp"

#include <sys/stat.h>

#include <fstream>
#include <sstream>
#include <vector>

#include "pcflow/geometry/io/atomic_file.hpp"

namespace pcflow {

FileDigests::FileDigests(std::filesystem::path store) : store_(std::move(store)) {
  if (store_.empty()) return;
  std::ifstream in(store_);
  std::string line;
  // one entry per line: digest size mtime inode path (the path last: it may hold spaces)
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    std::string hex;
    Remembered entry;
    if (!(fields >> hex >> entry.stat.size >> entry.stat.mtimeNanoseconds >> entry.stat.inode)) continue;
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
  std::error_code error;
  const std::string path = std::filesystem::absolute(file, error).lexically_normal().string();
  struct stat info {};
  if (error || ::stat(path.c_str(), &info) != 0 || !S_ISREG(info.st_mode)) return std::nullopt;
  const Stat stat{static_cast<std::uintmax_t>(info.st_size),
                  static_cast<std::int64_t>(info.st_mtim.tv_sec) * 1'000'000'000 + info.st_mtim.tv_nsec,
                  static_cast<std::uint64_t>(info.st_ino)};
  {
    std::lock_guard lock(mutex_);
    auto found = entries_.find(path);
    if (found != entries_.end() && found->second.stat == stat) return found->second.digest;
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
  entries_[path] = {stat, digest};
  changed_ = true;
  return digest;
}

void FileDigests::save() const {
  std::lock_guard lock(mutex_);
  if (store_.empty() || !changed_) return;
  AtomicFile out(store_);
  for (const auto& [path, entry] : entries_)
    out.stream() << entry.digest.hex() << ' ' << entry.stat.size << ' ' << entry.stat.mtimeNanoseconds << ' '
                 << entry.stat.inode << ' ' << path << '\n';
  out.commit();
}

}  // namespace pcflow
