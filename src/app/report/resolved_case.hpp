#pragma once
// The resolved case a run writes next to its results (RESULTS/case.toml, core/config_writer.hpp)
// read back as text, for the commands that look at a finished run (`frazil plot`, `frazil
// report`) without the case's mesh or the schema of the frazil that wrote it: its tables in
// file order, each with its keys (those the case sets, and the defaults written as comments,
// flagged), their values as written and their unit comments.

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace frazil::app {

struct ResolvedKey {
  std::string key;
  std::string value;        // as written: 0.001, "pipe", [0.5, 1.0]
  std::string unit;         // the unit of the comment after it ("s", "m/s"), or ""
  bool is_default = false;  // written as a comment: "# porosity = 0.5  # -, default"
};

struct ResolvedSection {
  std::string name;  // "time", "boundary.inlet"
  std::vector<ResolvedKey> keys;
  // The value of a key (set or default), or nullopt.
  std::optional<std::string> value(std::string_view key) const;
};

struct ResolvedCase {
  std::vector<ResolvedSection> sections;
  // The section of that name, or nullptr.
  const ResolvedSection* find(std::string_view name) const;
  // The sections "family.<name>" of a family ("boundary", "zone", "injector", "monitor").
  std::vector<const ResolvedSection*> family(std::string_view family) const;
  // A string value without its quotes, or `fallback`.
  std::string text(std::string_view section, std::string_view key,
                   const std::string& fallback = "") const;
  // The numbers of an array value ([0.5, 1.0]), or empty.
  std::vector<double> numbers(std::string_view section, std::string_view key) const;
};

ResolvedCase parse_resolved_case(std::string_view text);
// nullopt if the file does not exist or cannot be read.
std::optional<ResolvedCase> read_resolved_case(const std::filesystem::path& file);

}  // namespace frazil::app
