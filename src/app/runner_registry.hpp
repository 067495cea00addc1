#pragma once
// Runners: what `frazil run` executes for each `case.kind` (fluid only, particles only, the
// filter case, ...). A runner gets the validated case and the prepared results folder, builds
// its objects from the case (through the modules' parameter structs) and steps them.
//
// The run command has already: read and validated the case, created the results folder,
// written case.toml and opened log.txt. The runner writes series.csv (core/series_writer.hpp),
// its other outputs through core/atomic_file.hpp, shows a core/progress.hpp bar and times its
// phases in `context.timers` (the summary table is printed when it returns).
//
// It throws InputError for a problem with the case found late (use
// `context.config.error_at("mesh.file", ...)` to point at the key) and RunError when the run
// fails (divergence, I/O).

#include <filesystem>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "app/run_settings.hpp"
#include "core/phase_timers.hpp"
#include "core/resolved_config.hpp"

namespace frazil::app {

struct RunContext {
  const config::ResolvedConfig& config;
  const RunSettings& settings;
  std::filesystem::path results;  // the results folder, created
  PhaseTimers& timers;
};

using Runner = std::function<void(RunContext& context)>;

struct RunnerEntry {
  std::string kind;         // the case.kind value
  std::string description;  // one line, shown when listing kinds
  Runner run;
};

class RunnerRegistry {
 public:
  // Registers a runner; std::logic_error if the kind is already taken.
  void add(std::string kind, std::string description, Runner run);
  const RunnerEntry* find(std::string_view kind) const;
  const std::vector<RunnerEntry>& entries() const { return entries_; }
  // "fluid_channel, filter" or "none (no runner is registered in this build)".
  std::string kinds_text() const;

 private:
  std::vector<RunnerEntry> entries_;
};

// The runners of this build, registered explicitly in src/app/runners.cpp.
RunnerRegistry default_runners();

}  // namespace frazil::app
