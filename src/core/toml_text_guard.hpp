// Checks on raw case text made before it reaches the TOML parser.
//
// Debian's toml++ 3.x reaches __builtin_unreachable (undefined behaviour) when a non-ASCII
// character stands where TOML expects a bare key or whitespace, for example U+0490 inside a
// key name (found by tests/fuzz). TOML 1.0 allows non-ASCII characters only inside quoted
// strings and comments, so rejecting them everywhere else first loses no valid case file.
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>

namespace frazil::config {

// Whether `text` is well-formed UTF-8 (no overlong forms, surrogates or values past U+10FFFF).
bool is_utf8(std::string_view text);

// A character that TOML does not allow where it stands.
struct MisplacedCharacter {
  int line = 0;    // 1-based
  int column = 0;  // 1-based, in characters (code points), as toml++ counts them
  std::uint32_t code_point = 0;
};

// The first non-ASCII character outside quoted strings (basic, literal, multi-line) and
// comments, if any. A quote opens a string only where TOML allows one (after = [ , { . or at the
// start of a line); elsewhere toml++ reads it as part of a bare value. A UTF-8 byte-order mark at
// the very start is allowed. Malformed UTF-8 is not reported here: toml++ rejects it with its own
// message.
std::optional<MisplacedCharacter> find_non_ascii_outside_strings(std::string_view text);

}  // namespace frazil::config
