// The runners of this build: one line per `case.solver`.
//
// To add one: write src/app/runners/<solver>.cpp with
// `std::unique_ptr<PreparedRun> prepare_<solver>(const config::ResolvedConfig&, const
// RunSettings&)`, which builds the whole set-up (see app/runner_registry.hpp), declare it here
// and register it.
#include "app/runner_registry.hpp"

namespace frazil::app {

std::unique_ptr<PreparedRun> prepare_fluid(const config::ResolvedConfig& config,
                                           const RunSettings& settings);
std::unique_ptr<PreparedRun> prepare_coupled(const config::ResolvedConfig& config,
                                             const RunSettings& settings);

RunnerRegistry default_runners() {
  RunnerRegistry runners;
  runners.add("fluid",
              "the flow alone on any mesh: per-patch boundary conditions, face zones, monitors",
              Preparer(&prepare_fluid));
  runners.add("coupled",
              "fluid and ice particles on any mesh: walls, filter zones, injectors on patches; "
              "without [boundary] tables the paper's 2D filter channel (Marechal et al. 2014, §4)",
              Preparer(&prepare_coupled));
  return runners;
}

}  // namespace frazil::app
