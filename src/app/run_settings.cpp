#include "app/run_settings.hpp"

#include <algorithm>

namespace frazil::app {

double TimeSettings::fraction_done(std::int64_t step, Real time) const {
  if (steps) return std::clamp(static_cast<double>(step) / static_cast<double>(*steps), 0.0, 1.0);
  if (end_time) return std::clamp(time / *end_time, 0.0, 1.0);
  return 0.0;
}

RunSettings read_run_settings(const config::ResolvedConfig& config) {
  RunSettings s;
  s.case_info.name = config.get_string("case.name");
  s.case_info.kind = config.get_string("case.kind");
  s.case_info.description = config.get_string("case.description");

  s.time.dt = config.get_real("time.dt");
  if (config.has("time.end_time")) s.time.end_time = config.get_real("time.end_time");
  if (config.has("time.steps")) s.time.steps = config.get_int("time.steps");

  if (config.has("output.directory")) s.output.directory = config.get_string("output.directory");
  s.output.every_steps = config.get_int("output.every_steps");
  s.output.vtk = config.get_bool("output.vtk");
  s.output.figures = config.get_bool("output.figures");
  s.output.figure_format = config.get_string("output.figure_format");
  s.output.figure_times = config.get_real_array("output.figure_times");
  s.output.figure_width_px = static_cast<int>(config.get_int("output.figure_width_px"));
  s.output.figure_dpi = config.get_real("output.figure_dpi");

  s.physics.gravity = config.get_vec3("physics.gravity");
  return s;
}

}  // namespace frazil::app
