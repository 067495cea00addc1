#pragma once
// Base64 encoding and decoding (RFC 4648, standard alphabet, '=' padding), as VTK's XML
// "binary" format expects for inline data arrays.

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace frazil::io {

// Appends the base64 encoding of `bytes` to `out`.
void base64_append(std::span<const std::byte> bytes, std::string& out);
std::string base64_encode(std::span<const std::byte> bytes);

// The bytes `text` encodes. Whitespace is skipped; '=' padding ends the data. Returns nullopt
// for a character outside the alphabet or a final group of a single character.
std::optional<std::vector<std::byte>> base64_decode(std::string_view text);

}  // namespace frazil::io
