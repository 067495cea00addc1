#pragma once
// Base64 encoding (RFC 4648, standard alphabet, '=' padding), as VTK's XML "binary" format
// expects for inline data arrays.

#include <cstddef>
#include <span>
#include <string>

namespace frazil::io {

// Appends the base64 encoding of `bytes` to `out`.
void base64_append(std::span<const std::byte> bytes, std::string& out);
std::string base64_encode(std::span<const std::byte> bytes);

}  // namespace frazil::io
