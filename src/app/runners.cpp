// The runners of this build: one line per `case.kind`.
//
// To add one: write src/app/runners/<kind>.cpp with `void run_<kind>(RunContext&)` (see
// app/runner_registry.hpp for what the context holds), declare it here and register it:
//
//   void run_filter(RunContext& context);
//   ...
//   runners.add("filter", "2D filter clogging (Marechal et al. 2014)", &run_filter);
//
#include "app/runner_registry.hpp"

namespace frazil::app {

void run_filter(RunContext& context);
void run_cavity(RunContext& context);
void run_channel(RunContext& context);
void run_kovasznay(RunContext& context);

RunnerRegistry default_runners() {
  RunnerRegistry runners;
  runners.add("filter", "2D filter clogging by ice particles (Marechal et al. 2014, §4)",
              &run_filter);
  runners.add("cavity", "lid-driven cavity, fluid only (vs Ghia et al. 1982)", &run_cavity);
  runners.add("channel", "2D or 3D channel, fluid only (2D parabolic inlet: vs plane Poiseuille)",
              &run_channel);
  runners.add("kovasznay", "Kovasznay flow, fluid only (vs the exact solution)", &run_kovasznay);
  return runners;
}

}  // namespace frazil::app
