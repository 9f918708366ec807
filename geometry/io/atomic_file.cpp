#include "pcflow/geometry/io/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#include <xxhash.h>

#include <array>
#include <atomic>
#include <cerrno>
#include <cstring>
#include <new>
#include <ostream>
#include <stdexcept>
#include <streambuf>
#include <string>

#include "pcflow/geometry/io/format_error.hpp"

namespace pcflow {

namespace {

// A stream buffer over a POSIX file descriptor. std::ofstream would hide the
// descriptor (needed for fsync) and the errno of a failed write (needed to
// say "No space left on device"); this keeps both. It hashes what reaches
// the file, so the committed file's digest needs no second read.
class DescriptorBuffer : public std::streambuf {
 public:
  explicit DescriptorBuffer(int descriptor) : descriptor_(descriptor), hash_(XXH3_createState()) {
    if (!hash_) throw std::bad_alloc();
    XXH3_128bits_reset(hash_.get());
    setp(buffer_.data(), buffer_.data() + buffer_.size());
  }
  int error() const { return error_; }
  std::uintmax_t written() const { return written_; }
  std::array<std::uint8_t, 16> contentHash() const {
    XXH128_canonical_t canonical;
    XXH128_canonicalFromHash(&canonical, XXH3_128bits_digest(hash_.get()));
    std::array<std::uint8_t, 16> bytes;
    std::memcpy(bytes.data(), canonical.digest, bytes.size());
    return bytes;
  }

 protected:
  int_type overflow(int_type ch) override {
    if (!drain()) return traits_type::eof();
    if (!traits_type::eq_int_type(ch, traits_type::eof())) {
      *pptr() = traits_type::to_char_type(ch);
      pbump(1);
    }
    return traits_type::not_eof(ch);
  }
  std::streamsize xsputn(const char* data, std::streamsize count) override {
    if (count >= static_cast<std::streamsize>(buffer_.size())) {
      // Large blocks go straight to the file, after what is buffered.
      if (!drain() || !writeAll(data, static_cast<std::size_t>(count))) return 0;
      return count;
    }
    return std::streambuf::xsputn(data, count);
  }
  int sync() override { return drain() ? 0 : -1; }

 private:
  bool drain() {
    const auto pending = static_cast<std::size_t>(pptr() - pbase());
    const bool ok = writeAll(pbase(), pending);
    setp(buffer_.data(), buffer_.data() + buffer_.size());
    return ok;
  }
  bool writeAll(const char* data, std::size_t count) {
    if (error_) return false;
    while (count > 0) {
      const ssize_t written = ::write(descriptor_, data, count);
      if (written < 0) {
        if (errno == EINTR) continue;
        error_ = errno;
        return false;
      }
      XXH3_128bits_update(hash_.get(), data, static_cast<std::size_t>(written));
      written_ += static_cast<std::uintmax_t>(written);
      data += written;
      count -= static_cast<std::size_t>(written);
    }
    return true;
  }

  struct HashDeleter {
    void operator()(XXH3_state_t* state) const { XXH3_freeState(state); }
  };
  int descriptor_;
  int error_ = 0;  // errno of the first failed write
  std::uintmax_t written_ = 0;
  std::unique_ptr<XXH3_state_t, HashDeleter> hash_;
  std::array<char, std::size_t{1} << 16> buffer_{};
};

std::atomic<unsigned long> tempCounter{0};

[[noreturn]] void cannotWrite(const std::filesystem::path& file, const std::string& reason) {
  throw FormatError(file.string(), "cannot write '" + file.string() + "': " + reason);
}

}  // namespace

struct AtomicFile::Impl {
  std::filesystem::path finalPath;
  std::filesystem::path tempPath;
  int descriptor = -1;
  std::unique_ptr<DescriptorBuffer> buffer;
  std::unique_ptr<std::ostream> stream;
  bool committed = false;

  void closeDescriptor() {
    if (descriptor >= 0) ::close(descriptor);
    descriptor = -1;
  }
  // After a failure: nothing of this write may stay on disk.
  [[noreturn]] void abandon(const std::string& reason) {
    closeDescriptor();
    ::unlink(tempPath.c_str());
    cannotWrite(finalPath, reason);
  }
};

AtomicFile::AtomicFile(const std::filesystem::path& requestedPath, SpecialTarget special)
    : impl_(std::make_unique<Impl>()) {
  Impl& impl = *impl_;
  std::error_code ignored;
  // A symbolic link is written through, as cp and other tools do: its
  // target gets the new bytes and the link stays a link.
  // A dangling link gets its target created; 40 hops at most, as the kernel.
  std::filesystem::path finalPath = requestedPath;
  for (int hop = 0; hop < 40 && std::filesystem::is_symlink(finalPath, ignored); ++hop) {
    std::error_code unreadable;
    const std::filesystem::path target = std::filesystem::read_symlink(finalPath, unreadable);
    if (unreadable) break;
    finalPath = target.is_absolute() ? target : finalPath.parent_path() / target;
  }
  impl.finalPath = finalPath;
  if (std::filesystem::is_directory(finalPath, ignored)) cannotWrite(finalPath, "it is a folder");
  // A device, a FIFO or a socket would be replaced by the rename, not
  // written (as root, /dev/null became a regular file): refused.
  const std::filesystem::file_status existing = std::filesystem::status(finalPath, ignored);
  if (special == SpecialTarget::refuse && std::filesystem::exists(existing) &&
      !std::filesystem::is_regular_file(existing))
    cannotWrite(finalPath, "it is not a regular file (a device, FIFO or socket); name a file");
  const std::filesystem::path folder =
      finalPath.has_parent_path() ? finalPath.parent_path() : std::filesystem::path(".");
  // O_EXCL: a temp name left by a crashed process with the same pid is
  // never reused, the next counter value is tried instead.
  for (int attempt = 0; attempt < 100 && impl.descriptor < 0; ++attempt) {
    impl.tempPath = folder / ("." + finalPath.filename().string() + ".tmp-" +
                              std::to_string(::getpid()) + "-" + std::to_string(tempCounter++));
    impl.descriptor = ::open(impl.tempPath.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (impl.descriptor < 0 && errno != EEXIST) break;
  }
  if (impl.descriptor < 0) {
    const int error = errno;
    if (error == ENOENT && !std::filesystem::exists(folder, ignored))
      cannotWrite(finalPath, "the folder '" + folder.string() + "' does not exist");
    if (error == ENOTDIR) cannotWrite(finalPath, "'" + folder.string() + "' is not a folder");
    if (error == EACCES || error == EPERM || error == EROFS)
      cannotWrite(finalPath, "the folder '" + folder.string() + "' is not writable (" +
                                 std::strerror(error) + ")");
    cannotWrite(finalPath, std::strerror(error));
  }
  // An existing file keeps its permissions (a private file stays private).
  if (std::filesystem::is_regular_file(existing)) {
    struct stat info {};
    if (::stat(finalPath.c_str(), &info) == 0) ::fchmod(impl.descriptor, info.st_mode & 07777);
  }
  impl.buffer = std::make_unique<DescriptorBuffer>(impl.descriptor);
  impl.stream = std::make_unique<std::ostream>(impl.buffer.get());
}

AtomicFile::~AtomicFile() {
  if (!impl_) return;
  impl_->stream.reset();
  impl_->closeDescriptor();
  if (!impl_->committed) ::unlink(impl_->tempPath.c_str());
}

std::ostream& AtomicFile::stream() { return *impl_->stream; }

CommittedFile AtomicFile::commit() {
  Impl& impl = *impl_;
  if (impl.committed) throw std::logic_error("AtomicFile::commit called twice");
  if (impl.descriptor < 0) cannotWrite(impl.finalPath, "an earlier commit failed");
  impl.stream->flush();
  if (!*impl.stream) {
    const int error = impl.buffer->error();
    impl.abandon(error ? std::strerror(error) : "the stream failed");
  }
  if (::fsync(impl.descriptor) != 0) impl.abandon(std::strerror(errno));
  const int descriptor = impl.descriptor;
  impl.descriptor = -1;
  if (::close(descriptor) != 0) impl.abandon(std::strerror(errno));
  if (::rename(impl.tempPath.c_str(), impl.finalPath.c_str()) != 0)
    impl.abandon(std::strerror(errno));
  impl.committed = true;
  // Make the rename itself durable. Best effort: some file systems refuse
  // fsync on a folder, and the file's content is already safe.
  const std::filesystem::path folder =
      impl.finalPath.has_parent_path() ? impl.finalPath.parent_path() : std::filesystem::path(".");
  const int folderDescriptor = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (folderDescriptor >= 0) {
    ::fsync(folderDescriptor);
    ::close(folderDescriptor);
  }
  return {impl.finalPath, impl.buffer->written(), impl.buffer->contentHash()};
}

const std::filesystem::path& AtomicFile::path() const { return impl_->finalPath; }
const std::filesystem::path& AtomicFile::tempPath() const { return impl_->tempPath; }

}  // namespace pcflow
