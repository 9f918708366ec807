#include "pcflow/graph/digest.hpp"

#include <xxhash.h>

#include <stdexcept>

namespace pcflow {

std::string Digest::hex() const {
  static constexpr char kDigits[] = "0123456789abcdef";
  std::string out(32, '0');
  for (std::size_t i = 0; i < bytes.size(); ++i) {
    out[2 * i] = kDigits[bytes[i] >> 4];
    out[2 * i + 1] = kDigits[bytes[i] & 15];
  }
  return out;
}

Digest Digest::fromHex(std::string_view hex) {
  auto nibble = [&](char c) -> std::uint8_t {
    if (c >= '0' && c <= '9') return static_cast<std::uint8_t>(c - '0');
    if (c >= 'a' && c <= 'f') return static_cast<std::uint8_t>(c - 'a' + 10);
    throw std::invalid_argument("not a digest: '" + std::string(hex) + "'");
  };
  if (hex.size() != 32) throw std::invalid_argument("not a digest: '" + std::string(hex) + "'");
  Digest digest;
  for (std::size_t i = 0; i < 16; ++i)
    digest.bytes[i] = static_cast<std::uint8_t>(nibble(hex[2 * i]) << 4 | nibble(hex[2 * i + 1]));
  return digest;
}

void Hasher::StateDeleter::operator()(XXH3_state_s* state) const { XXH3_freeState(state); }

Hasher::Hasher() : state_(XXH3_createState()) {
  if (!state_) throw std::bad_alloc();
  XXH3_128bits_reset(state_.get());
}
Hasher::~Hasher() = default;

Hasher& Hasher::raw(const void* data, std::size_t size) {
  XXH3_128bits_update(state_.get(), data, size);
  return *this;
}
Hasher& Hasher::u64(std::uint64_t value) { return raw(&value, sizeof value); }
Hasher& Hasher::bytes(const void* data, std::size_t size) { return u64(size).raw(data, size); }
Hasher& Hasher::text(std::string_view text) { return bytes(text.data(), text.size()); }
Hasher& Hasher::digest(const Digest& value) { return raw(value.bytes.data(), value.bytes.size()); }

static Digest toDigest(XXH128_hash_t hash) {
  XXH128_canonical_t canonical;
  XXH128_canonicalFromHash(&canonical, hash);
  Digest digest;
  for (std::size_t i = 0; i < 16; ++i) digest.bytes[i] = canonical.digest[i];
  return digest;
}

Digest Hasher::finish() const { return toDigest(XXH3_128bits_digest(state_.get())); }

Digest digestOf(const void* data, std::size_t size) { return toDigest(XXH3_128bits(data, size)); }

std::uint64_t checksum64(const void* data, std::size_t size) { return XXH3_64bits(data, size); }

}  // namespace pcflow
