#pragma once
// A small results folder from a real run, for the tests of the commands that read one back
// (`frazil plot`, `frazil report`): the paper's filter case (cases/filter2d/case.toml) shrunk to
// a 1 cm x 1 cm channel of 10 x 10 cells with the filter 4 mm from the inlet, fuel at 0.3 m/s
// and 50 000 ppm of ice, 24 steps of 1 ms: the first particles are captured after 10 steps.
// VTK files every 8 steps, figures at 8 and 16 ms (and at the end). About 1 s.

#include <filesystem>
#include <string>
#include <vector>

#include "app/runner_registry.hpp"
#include "cli_harness.hpp"

namespace frazil::app::testing {

inline constexpr int kShortFilterSteps = 24;

inline std::vector<std::string> short_filter_run_args(const std::filesystem::path& out) {
  const std::string kase = std::string(FRAZIL_SOURCE_DIR) + "/cases/filter2d/case.toml";
  std::vector<std::string> args{"run", kase, "--out", out.string()};
  for (const std::string& set : std::vector<std::string>{
           "mesh.length=0.01", "mesh.height=0.01", "mesh.filter_x=0.004", "mesh.nx=10",
           "mesh.ny=10", "fluid.inlet_velocity=0.3", "injection.concentration_ppm=50000",
           "time.steps=" + std::to_string(kShortFilterSteps), "output.every_steps=8",
           "output.figure_times=[0.008, 0.016]"}) {
    args.push_back("--set");
    args.push_back(set);
  }
  return args;
}

// Runs the case into `out` (removed first); the run's exit code.
inline CliResult short_filter_run(const std::filesystem::path& out) {
  std::filesystem::remove_all(out);
  return run_in_process(short_filter_run_args(out), default_runners());
}

}  // namespace frazil::app::testing
