#pragma once
// The schema of a frazil case file: every section of every module, declared in
// src/app/schema/<section>.cpp and listed in case_schema.cpp.

#include "core/config_schema.hpp"

namespace frazil::app {

// The full schema, built (and its declarations checked) on first use.
const config::Schema& case_schema();

// A freshly built schema (what case_schema() holds); throws std::logic_error on a declaration
// mistake.
config::Schema build_case_schema();

// The command that regenerates docs/case-format.md from the schema.
inline constexpr const char* kRegenerateCaseFormat =
    "build/release/src/app/frazil schema --markdown > docs/case-format.md";

}  // namespace frazil::app
