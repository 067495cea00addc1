// Pieces shared by the subcommands.
#include <fmt/format.h>

#include "app/commands/commands.hpp"

namespace frazil::app {

const RunnerEntry& find_runner(const config::ResolvedConfig& config,
                               const RunnerRegistry& runners) {
  const std::string& kind = config.get_string("case.kind");
  if (const RunnerEntry* runner = runners.find(kind)) return *runner;
  throw config.error_at("case.kind", fmt::format("no runner for kind \"{}\"; available kinds: {}",
                                                 kind, runners.kinds_text()));
}

void add_set_option(CLI::App& command, std::vector<std::string>& overrides) {
  command
      .add_option("--set", overrides,
                  "Override a case key: --set section.key=value (TOML value; repeatable)")
      ->type_name("KEY=VALUE")
      ->allow_extra_args(false);
}

}  // namespace frazil::app
