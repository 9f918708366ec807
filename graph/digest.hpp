// XXH3-128 content digests: what the cache keys, value identities and
// snapshot payload checks are made of.
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>

struct XXH3_state_s;

namespace pcflow {

struct Digest {
  std::array<std::uint8_t, 16> bytes{};

  std::string hex() const;                       // 32 lowercase hex digits
  static Digest fromHex(std::string_view hex);   // throws std::invalid_argument
  bool operator==(const Digest&) const = default;
  auto operator<=>(const Digest&) const = default;
};

// Streaming XXH3-128. Fields are fed with their sizes where ambiguity could
// arise (text(), bytes()), so distinct field sequences never collide by
// concatenation.
class Hasher {
 public:
  Hasher();
  ~Hasher();
  Hasher(const Hasher&) = delete;
  Hasher& operator=(const Hasher&) = delete;

  Hasher& raw(const void* data, std::size_t size);
  Hasher& bytes(const void* data, std::size_t size);  // size-prefixed
  Hasher& text(std::string_view text);                // size-prefixed
  Hasher& u64(std::uint64_t value);
  Hasher& digest(const Digest& value);
  template <class T>
  Hasher& array(std::span<const T> values) {
    return bytes(values.data(), values.size_bytes());
  }
  Digest finish() const;

 private:
  struct StateDeleter {
    void operator()(XXH3_state_s* state) const;
  };
  std::unique_ptr<XXH3_state_s, StateDeleter> state_;
};

Digest digestOf(const void* data, std::size_t size);

// XXH3-64 of a buffer: payload checksums in the disk cache.
std::uint64_t checksum64(const void* data, std::size_t size);

}  // namespace pcflow
