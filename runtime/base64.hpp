// Base64 (RFC 4648) for binary payloads inside JSON snapshot files.
#pragma once
#include <string>
#include <string_view>

namespace pcflow {

std::string base64Encode(std::string_view bytes);
// Throws std::invalid_argument on a character outside the alphabet or a bad length.
std::string base64Decode(std::string_view text);

}  // namespace pcflow
