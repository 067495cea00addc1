// Base64 encoding, RFC 4648 section 4: each 3 input bytes become 4 characters of the alphabet
// A-Z a-z 0-9 + /; a final group of 1 or 2 bytes is padded with '='.

#include "io/base64.hpp"

#include <cstdint>

namespace frazil::io {

namespace {
constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
}

void base64_append(std::span<const std::byte> bytes, std::string& out) {
  const std::size_t n = bytes.size();
  out.reserve(out.size() + (n + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 3 <= n; i += 3) {
    const std::uint32_t v = (std::to_integer<std::uint32_t>(bytes[i]) << 16) |
                            (std::to_integer<std::uint32_t>(bytes[i + 1]) << 8) |
                            std::to_integer<std::uint32_t>(bytes[i + 2]);
    out.push_back(kAlphabet[(v >> 18) & 63]);
    out.push_back(kAlphabet[(v >> 12) & 63]);
    out.push_back(kAlphabet[(v >> 6) & 63]);
    out.push_back(kAlphabet[v & 63]);
  }
  const std::size_t rest = n - i;
  if (rest == 0) return;
  std::uint32_t v = std::to_integer<std::uint32_t>(bytes[i]) << 16;
  if (rest == 2) v |= std::to_integer<std::uint32_t>(bytes[i + 1]) << 8;
  out.push_back(kAlphabet[(v >> 18) & 63]);
  out.push_back(kAlphabet[(v >> 12) & 63]);
  out.push_back(rest == 2 ? kAlphabet[(v >> 6) & 63] : '=');
  out.push_back('=');
}

std::string base64_encode(std::span<const std::byte> bytes) {
  std::string out;
  base64_append(bytes, out);
  return out;
}

}  // namespace frazil::io
