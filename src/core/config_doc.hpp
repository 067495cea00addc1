#pragma once
// The case-file reference generated from the schema: `frazil schema` (plain text for a
// terminal) and `frazil schema --markdown` (docs/case-format.md).

#include <string>

#include "core/config_schema.hpp"

namespace frazil::config {

// docs/case-format.md: an introduction, then one table per section (key, type, unit, default,
// allowed values, description). `regenerate_command` is quoted in the "generated" notice.
std::string schema_markdown(const Schema& schema, const std::string& regenerate_command);

// The same content for a terminal: one block per section, one line per key.
std::string schema_text(const Schema& schema);

}  // namespace frazil::config
