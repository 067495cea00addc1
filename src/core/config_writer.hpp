#pragma once
// Writes a resolved case back as TOML: every key that has a value, defaults filled in, the
// unit and origin of each value as a comment, and the frazil version and git hash in the header
// comment. Reading the text back with the same schema gives the same values.

#include <string>

#include "core/resolved_config.hpp"

namespace frazil::config {

std::string to_toml(const ResolvedConfig& config);

}  // namespace frazil::config
