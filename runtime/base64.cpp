#include "pcflow/runtime/base64.hpp"

#include <array>
#include <stdexcept>

namespace pcflow {

static constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

static unsigned byteAt(std::string_view bytes, std::size_t i) { return static_cast<unsigned char>(bytes[i]); }

std::string base64Encode(std::string_view bytes) {
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const unsigned word = byteAt(bytes, i) << 16 | byteAt(bytes, i + 1) << 8 | byteAt(bytes, i + 2);
    for (int shift = 18; shift >= 0; shift -= 6) out += kAlphabet[word >> shift & 63];
  }
  const std::size_t rest = bytes.size() - i;
  if (rest) {
    unsigned word = byteAt(bytes, i) << 16;
    if (rest == 2) word |= byteAt(bytes, i + 1) << 8;
    out += kAlphabet[word >> 18 & 63];
    out += kAlphabet[word >> 12 & 63];
    out += rest == 2 ? kAlphabet[word >> 6 & 63] : '=';
    out += '=';
  }
  return out;
}

std::string base64Decode(std::string_view text) {
  static const std::array<int, 256> table = [] {
    std::array<int, 256> values{};
    values.fill(-1);
    for (int i = 0; i < 64; ++i) values[static_cast<unsigned char>(kAlphabet[i])] = i;
    return values;
  }();
  if (text.size() % 4) throw std::invalid_argument("base64 text length is not a multiple of 4");
  std::string out;
  out.reserve(text.size() / 4 * 3);
  for (std::size_t i = 0; i < text.size(); i += 4) {
    unsigned word = 0;
    int padding = 0;
    for (std::size_t j = 0; j < 4; ++j) {
      const char c = text[i + j];
      if (c == '=' && i + 4 == text.size() && j >= 2) {
        ++padding;
        word <<= 6;
        continue;
      }
      const int value = table[static_cast<unsigned char>(c)];
      if (value < 0 || padding) throw std::invalid_argument("invalid base64 character");
      word = word << 6 | static_cast<unsigned>(value);
    }
    out += static_cast<char>(word >> 16 & 255);
    if (padding < 2) out += static_cast<char>(word >> 8 & 255);
    if (padding < 1) out += static_cast<char>(word & 255);
  }
  return out;
}

}  // namespace pcflow
