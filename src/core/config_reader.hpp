#pragma once
// Reads a TOML case file against the schema (core/config_schema.hpp).
//
// Steps: parse with toml++; check every table and key against the schema (unknown ones are
// errors, with the closest valid name suggested); convert each value to its key's type and
// check its range; apply `--set section.key=value` overrides, validated the same way; fill in
// defaults; check required keys and exactly-one-of groups.
//
// Every problem becomes a Diagnostic "FILE:LINE:COL: error: MESSAGE" naming the key's full path,
// what was found and what is allowed. All problems are collected; a CaseError carries them
// (its what() is the first one, in file order).

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "core/config_schema.hpp"
#include "core/error.hpp"
#include "core/resolved_config.hpp"

namespace frazil::config {

struct Diagnostic {
  SourceLocation where;
  std::string message;

  // "case.toml:3:11: error: fluid.density = -1.0 is out of range: must be > 0 (kg/m^3)"
  std::string to_string() const;
};

// An invalid case: one or more diagnostics. An InputError (exit code 2).
class CaseError : public InputError {
 public:
  explicit CaseError(std::vector<Diagnostic> diagnostics);
  const std::vector<Diagnostic>& diagnostics() const { return diagnostics_; }

 private:
  std::vector<Diagnostic> diagnostics_;
};

// Reads and validates a case file. `overrides` are "section.key=value" texts from `--set`:
// the value is a TOML value (3, 1.5e-3, true, [0.0, -9.81, 0.0], "text"); string and enum
// values may also be given bare (--set output.figure_format=svg).
// Throws CaseError for an invalid case, InputError when the file cannot be read.
ResolvedConfig read_case_file(const Schema& schema, const std::filesystem::path& file,
                              const std::vector<std::string>& overrides = {});

// The same for a case held in memory; `source_name` stands for the file name in messages.
ResolvedConfig read_case_text(const Schema& schema, std::string_view text,
                              const std::string& source_name,
                              const std::vector<std::string>& overrides = {});

}  // namespace frazil::config
