#include "core/error.hpp"

#include <fmt/format.h>

namespace frazil {

std::string format_location(const SourceLocation& where) {
  if (where.file.empty()) return {};
  if (where.line <= 0) return fmt::format("{}: ", where.file);
  if (where.column <= 0) return fmt::format("{}:{}: ", where.file, where.line);
  return fmt::format("{}:{}:{}: ", where.file, where.line, where.column);
}

InputError::InputError(const std::string& message, SourceLocation where)
    : std::runtime_error(format_location(where) + "error: " + message),
      where_(std::move(where)),
      message_(message) {}

}  // namespace frazil
