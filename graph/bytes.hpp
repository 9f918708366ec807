// Binary serialization buffers for the disk cache and snapshot payloads.
// Little-endian host layout (the build fingerprint names the architecture, so
// a cache is never read on another one).
//
// Plain bytes (snapshots) hold every array inline. Bytes written with a
// BlobStore (the disk cache) hold each large array as a reference to a blob
// named by its content's digest, so an array that several values share (a
// cloud's positions, inherited by every node downstream) is stored once.
#pragma once
#include <cstdint>
#include <cstring>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "pcflow/geometry/types.hpp"
#include "pcflow/graph/digest.hpp"

namespace pcflow {

// Types stored by copying their bytes: trivially copyable ones, and Vec3
// (three contiguous doubles, though Eigen declares its own copy operations).
template <class T>
inline constexpr bool kByteCopyable = std::is_trivially_copyable_v<T>;
template <>
inline constexpr bool kByteCopyable<Vec3> = true;

// Thrown when serialized bytes are truncated or inconsistent.
class CorruptData : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Content-addressed storage for large arrays: each blob is named by the
// XXH3-128 digest of its bytes.
class BlobStore {
 public:
  virtual ~BlobStore() = default;
  // Keeps `size` bytes under `digest` unless a blob of that name is there.
  virtual void put(const Digest& digest, const void* data, std::size_t size) const = 0;
  // CorruptData unless the blob exists and holds `size` bytes: checked
  // before the reader allocates for them.
  virtual void expect(const Digest& digest, std::size_t size) const = 0;
  // Reads the blob into `into` (`size` bytes); CorruptData when it is gone
  // or its bytes fail its digest.
  virtual void get(const Digest& digest, void* into, std::size_t size) const = 0;
};

// Arrays this large or larger go to the blob store; smaller ones stay inline.
inline constexpr std::size_t kBlobMinBytes = 64 * 1024;

// A blob an array was written to.
struct BlobRef {
  Digest digest;
  std::uint64_t size = 0;
};

class ByteWriter {
 public:
  ByteWriter() = default;
  explicit ByteWriter(const BlobStore* blobs) : blobs_(blobs) {}

  template <class T>
    requires kByteCopyable<T>
  void put(const T& value) {
    append(&value, sizeof value);
  }
  void text(std::string_view text) {
    put<std::uint64_t>(text.size());
    append(text.data(), text.size());
  }
  template <class T>
    requires kByteCopyable<T>
  void array(std::span<const T> values) {
    elements(values.data(), values.size(), sizeof(T));
  }
  // `count` elements of `elementSize` bytes: the count, then the bytes
  // inline, or (with a blob store, and at least kBlobMinBytes) a flag and
  // the digest of the blob that holds them.
  void elements(const void* data, std::size_t count, std::size_t elementSize) {
    put<std::uint64_t>(count);
    const std::size_t size = count * elementSize;
    if (blobs_) {
      const bool inBlob = size >= kBlobMinBytes;
      put<std::uint8_t>(inBlob);
      if (inBlob) {
        const Digest digest = digestOf(data, size);
        blobs_->put(digest, data, size);
        put(digest.bytes);
        blobRefs_.push_back({digest, size});
        return;
      }
    }
    append(data, size);
  }
  void append(const void* data, std::size_t size) {
    const auto* begin = static_cast<const char*>(data);
    buffer_.insert(buffer_.end(), begin, begin + size);
  }
  const std::string& bytes() const { return buffer_; }
  std::string release() { return std::move(buffer_); }
  // The blobs the bytes refer to, in the order written.
  const std::vector<BlobRef>& blobRefs() const { return blobRefs_; }

 private:
  std::string buffer_;
  const BlobStore* blobs_ = nullptr;
  std::vector<BlobRef> blobRefs_;
};

class ByteReader {
 public:
  // `blobs` must be the store the bytes were written with (or null for plain bytes).
  explicit ByteReader(std::string_view bytes, const BlobStore* blobs = nullptr) : bytes_(bytes), blobs_(blobs) {}

  template <class T>
    requires kByteCopyable<T>
  T get() {
    T value;
    std::memcpy(static_cast<void*>(&value), take(sizeof value), sizeof value);
    return value;
  }
  std::string text() {
    const auto size = count(1);
    return std::string(take(size), size);
  }
  template <class T>
    requires kByteCopyable<T>
  std::vector<T> array() {
    const auto size = get<std::uint64_t>();
    if (blobs_ && get<std::uint8_t>()) {
      Digest digest;
      digest.bytes = get<decltype(Digest::bytes)>();
      if (size > SIZE_MAX / sizeof(T)) throw CorruptData("serialized count exceeds the data");
      blobs_->expect(digest, size * sizeof(T));
      std::vector<T> values(size);
      blobs_->get(digest, values.data(), size * sizeof(T));
      return values;
    }
    checkCount(size, sizeof(T));
    std::vector<T> values(size);
    if (size) std::memcpy(static_cast<void*>(values.data()), take(size * sizeof(T)), size * sizeof(T));
    return values;
  }
  bool atEnd() const { return offset_ == bytes_.size(); }
  void expectEnd() const {
    if (!atEnd()) throw CorruptData("trailing bytes after the serialized value");
  }

 private:
  // An element count, checked against the bytes left so that a corrupt
  // count never triggers a huge allocation.
  std::size_t count(std::size_t elementSize) { return checkCount(get<std::uint64_t>(), elementSize); }
  std::size_t checkCount(std::uint64_t size, std::size_t elementSize) const {
    if (elementSize && size > (bytes_.size() - offset_) / elementSize)
      throw CorruptData("serialized count exceeds the data");
    return static_cast<std::size_t>(size);
  }
  const char* take(std::size_t size) {
    if (size > bytes_.size() - offset_) throw CorruptData("serialized data is truncated");
    const char* at = bytes_.data() + offset_;
    offset_ += size;
    return at;
  }
  std::string_view bytes_;
  const BlobStore* blobs_ = nullptr;
  std::size_t offset_ = 0;
};

}  // namespace pcflow
