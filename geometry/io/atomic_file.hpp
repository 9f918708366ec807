// A file that appears under its final name complete or not at all.
#pragma once
#include <array>
#include <cstdint>
#include <filesystem>
#include <iosfwd>
#include <memory>

namespace pcflow {

// What commit() put under the final name, hashed as the bytes were written:
// reading the file back afterwards could see another process's bytes.
struct CommittedFile {
  std::filesystem::path path;  // the final name, as given
  std::uintmax_t size = 0;
  // XXH3-128 of the bytes in canonical (big-endian) order, the bytes of a
  // pcflow::Digest of the same content
  std::array<std::uint8_t, 16> contentHash{};
};

// Writes go to a temporary file next to the final one (same folder, so the
// rename cannot cross file systems), named .NAME.tmp-PID-COUNTER. commit()
// flushes, fsyncs and renames it onto the final name; if commit() is never
// reached (an exception, a cancelled run) the destructor removes it, and the
// final name keeps whatever it held before.
// A final name that is a symbolic link is written through: the bytes go to
// the link's target (path() and the result name it), the link stays.
// What to do when the final name is a device, a FIFO or a socket: refuse
// (a user's output: renaming over /dev/null would replace the device), or
// replace it (pcflow's own store files, where a planted FIFO must not block
// the cache).
enum class SpecialTarget { refuse, replace };

class AtomicFile {
 public:
  // FormatError "cannot write 'PATH': ..." when the folder does not exist, is
  // not writable, or PATH is a folder (or, with SpecialTarget::refuse, a
  // device, FIFO or socket).
  explicit AtomicFile(const std::filesystem::path& finalPath, SpecialTarget special = SpecialTarget::refuse);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::ostream& stream();
  // FormatError "cannot write 'PATH': <strerror>" on any failure (a write
  // error such as a full disk, fsync, rename); the temp file is then removed.
  CommittedFile commit();

  const std::filesystem::path& path() const;      // the final name
  const std::filesystem::path& tempPath() const;  // where the bytes are until commit()

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace pcflow
