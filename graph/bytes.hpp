// Binary serialization buffers for the disk cache and snapshot payloads.
// Little-endian host layout (the build fingerprint names the architecture, so
// a cache is never read on another one).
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

class ByteWriter {
 public:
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
    put<std::uint64_t>(values.size());
    append(values.data(), values.size_bytes());
  }
  void append(const void* data, std::size_t size) {
    const auto* begin = static_cast<const char*>(data);
    buffer_.insert(buffer_.end(), begin, begin + size);
  }
  const std::string& bytes() const { return buffer_; }
  std::string release() { return std::move(buffer_); }

 private:
  std::string buffer_;
};

class ByteReader {
 public:
  explicit ByteReader(std::string_view bytes) : bytes_(bytes) {}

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
    const auto size = count(sizeof(T));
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
  std::size_t count(std::size_t elementSize) {
    const auto size = get<std::uint64_t>();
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
  std::size_t offset_ = 0;
};

}  // namespace pcflow
