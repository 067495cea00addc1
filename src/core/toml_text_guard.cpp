#include "core/toml_text_guard.hpp"

#include <optional>

namespace frazil::config {

namespace {

// Length of the UTF-8 sequence that starts with `byte` (1 for ASCII and stray bytes).
std::size_t sequence_length(unsigned char byte) {
  if ((byte & 0xE0) == 0xC0) return 2;
  if ((byte & 0xF0) == 0xE0) return 3;
  if ((byte & 0xF8) == 0xF0) return 4;
  return 1;
}

// The code point of the well-formed multi-byte sequence at `at` (no overlong forms,
// surrogates or values past U+10FFFF), or nothing.
std::optional<std::uint32_t> decode_sequence(std::string_view text, std::size_t at) {
  const auto lead = static_cast<unsigned char>(text[at]);
  const std::size_t length = sequence_length(lead);
  if (lead < 0x80 || length == 1 || at + length > text.size()) return std::nullopt;
  constexpr unsigned char kLeadMask[] = {0, 0x7F, 0x1F, 0x0F, 0x07};
  std::uint32_t code = lead & kLeadMask[length];
  for (std::size_t k = 1; k < length; ++k) {
    const auto next = static_cast<unsigned char>(text[at + k]);
    if ((next & 0xC0) != 0x80) return std::nullopt;
    code = (code << 6) | (next & 0x3F);
  }
  constexpr std::uint32_t kSmallest[] = {0, 0, 0x80, 0x800, 0x10000};
  if (code < kSmallest[length] || code > 0x10FFFF || (code >= 0xD800 && code <= 0xDFFF)) {
    return std::nullopt;
  }
  return code;
}

enum class Context { code, comment, basic, literal, multiline_basic, multiline_literal };

}  // namespace

bool is_utf8(std::string_view text) {
  std::size_t i = 0;
  while (i < text.size()) {
    const auto byte = static_cast<unsigned char>(text[i]);
    if (byte < 0x80) {
      ++i;
    } else if (decode_sequence(text, i)) {
      i += sequence_length(byte);
    } else {
      return false;
    }
  }
  return true;
}

std::optional<MisplacedCharacter> find_non_ascii_outside_strings(std::string_view text) {
  Context context = Context::code;
  int line = 1;
  int column = 1;
  // The last non-blank character of code on this line ('\n' at its start). A quote opens a
  // string only where TOML can have one, after = [ , { . or at the start of a line: toml++
  // scans a quote inside a bare value (1979-05-"7T0...) as part of that value, and then the
  // non-ASCII characters after it too (found by tests/fuzz).
  char previous = '\n';
  auto may_open_string = [&]() {
    return previous == '\n' || previous == '=' || previous == '[' || previous == ',' ||
           previous == '{' || previous == '.';
  };
  std::size_t i = text.substr(0, 3) == "\xEF\xBB\xBF" ? 3 : 0;
  auto starts_with = [&](std::string_view token) { return text.substr(i, token.size()) == token; };
  // Closes a multi-line string at `i`: the delimiter may be followed by up to two quotes that
  // belong to the string (TOML 1.0), so take up to five quote characters in all.
  auto close_multiline = [&](char quote) {
    std::size_t run = 0;
    while (run < 5 && i + run < text.size() && text[i + run] == quote) ++run;
    i += run;
    column += static_cast<int>(run);
    context = Context::code;
    previous = quote;
  };
  while (i < text.size()) {
    const char c = text[i];
    const auto byte = static_cast<unsigned char>(c);
    if (c == '\n') {
      ++line;
      column = 1;
      ++i;
      previous = '\n';
      // A newline ends comments and (invalid) one-line strings; the parser reports the latter.
      if (context == Context::comment || context == Context::basic || context == Context::literal) {
        context = Context::code;
      }
      continue;
    }
    if (byte >= 0x80) {
      // Malformed UTF-8 is left to the parser, which reports it; a stray byte counts as one.
      const std::optional<std::uint32_t> code = decode_sequence(text, i);
      if (code && context == Context::code) return MisplacedCharacter{line, column, *code};
      i += code ? sequence_length(byte) : 1;
      ++column;
      continue;
    }
    switch (context) {
      case Context::code:
        if (c == '#') {
          context = Context::comment;
        } else if ((c == '"' || c == '\'') && !may_open_string()) {
          previous = c;  // not a string here: the parser reports the misplaced quote
        } else if (starts_with("\"\"\"")) {
          context = Context::multiline_basic;
          i += 2;
          column += 2;
        } else if (starts_with("'''")) {
          context = Context::multiline_literal;
          i += 2;
          column += 2;
        } else if (c == '"') {
          context = Context::basic;
        } else if (c == '\'') {
          context = Context::literal;
        } else if (c != ' ' && c != '\t' && c != '\r') {
          previous = c;
        }
        break;
      case Context::comment:
        break;
      case Context::basic:
      case Context::multiline_basic:
        if (c == '\\' && i + 1 < text.size() && text[i + 1] != '\n') {
          // Skip the escaped character too: an escaped quote does not close the string.
          i += 1 + sequence_length(static_cast<unsigned char>(text[i + 1]));
          column += 2;
          continue;
        }
        if (context == Context::multiline_basic && starts_with("\"\"\"")) {
          close_multiline('"');
          continue;
        }
        if (context == Context::basic && c == '"') {
          context = Context::code;
          previous = c;
        }
        break;
      case Context::literal:
        if (c == '\'') {
          context = Context::code;
          previous = c;
        }
        break;
      case Context::multiline_literal:
        if (starts_with("'''")) {
          close_multiline('\'');
          continue;
        }
        break;
    }
    ++i;
    ++column;
  }
  return std::nullopt;
}

}  // namespace frazil::config
