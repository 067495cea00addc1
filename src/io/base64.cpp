// Base64 encoding and decoding, RFC 4648 section 4: each 3 input bytes become 4 characters of
// the alphabet A-Z a-z 0-9 + /; a final group of 1 or 2 bytes is padded with '='.

#include "io/base64.hpp"

#include <cstdint>

namespace frazil::io {

namespace {
constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

// The 6-bit value of an alphabet character, -1 for any other.
int sextet(char c) {
  if (c >= 'A' && c <= 'Z') return c - 'A';
  if (c >= 'a' && c <= 'z') return c - 'a' + 26;
  if (c >= '0' && c <= '9') return c - '0' + 52;
  if (c == '+') return 62;
  if (c == '/') return 63;
  return -1;
}
}  // namespace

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

std::optional<std::vector<std::byte>> base64_decode(std::string_view text) {
  std::vector<std::byte> out;
  out.reserve(text.size() / 4 * 3 + 3);
  std::uint32_t group = 0;
  int n = 0;  // characters in the current group
  for (const char c : text) {
    if (c == ' ' || c == '\n' || c == '\r' || c == '\t') continue;
    if (c == '=') break;
    const int v = sextet(c);
    if (v < 0) return std::nullopt;
    group = (group << 6) | static_cast<std::uint32_t>(v);
    if (++n == 4) {
      out.push_back(static_cast<std::byte>((group >> 16) & 0xff));
      out.push_back(static_cast<std::byte>((group >> 8) & 0xff));
      out.push_back(static_cast<std::byte>(group & 0xff));
      group = 0;
      n = 0;
    }
  }
  if (n == 1) return std::nullopt;
  if (n == 2) out.push_back(static_cast<std::byte>((group >> 4) & 0xff));
  if (n == 3) {
    out.push_back(static_cast<std::byte>((group >> 10) & 0xff));
    out.push_back(static_cast<std::byte>((group >> 2) & 0xff));
  }
  return out;
}

}  // namespace frazil::io
