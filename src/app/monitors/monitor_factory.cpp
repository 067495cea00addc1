#include "app/monitors/monitor_factory.hpp"

#include "app/monitors/line_monitor.hpp"
#include "app/monitors/series_monitors.hpp"
#include "app/monitors/valve_monitor.hpp"
#include "app/setup/case_expressions.hpp"
#include "core/config_reader.hpp"

namespace frazil::app {

std::vector<std::unique_ptr<Monitor>> build_monitors(
    const config::ResolvedConfig& config, const mesh::Mesh& mesh, Real density,
    const std::vector<const fluid::Valve*>& valves) {
  std::vector<std::unique_ptr<Monitor>> monitors;
  std::vector<config::Diagnostic> problems;
  const expr::Constants constants = case_constants(config);
  for (const config::ResolvedTable& t : config.tables("monitor")) {
    // The coupled set-up builds these: they need the particles.
    if (t.type() == "deposit" || t.type() == "passage") continue;
    t.mark_used();
    try {
      const std::string& type = t.type();
      if (type == "forces") {
        monitors.push_back(make_forces_monitor(t, mesh, density));
      } else if (type == "pressure_difference") {
        monitors.push_back(make_pressure_difference_monitor(t, mesh));
      } else if (type == "flow_rate") {
        monitors.push_back(make_flow_rate_monitor(t, mesh));
      } else if (type == "probes") {
        monitors.push_back(make_probes_monitor(t, mesh));
      } else if (type == "line") {
        monitors.push_back(make_line_monitor(t, mesh));
      } else if (type == "valve") {
        monitors.push_back(make_valve_monitor(t, valves, mesh.dim()));
      } else if (type == "field_stats") {
        monitors.push_back(make_field_stats_monitor(t));
      } else {
        monitors.push_back(make_error_norm_monitor(t, constants));
      }
    } catch (const InputError& e) {
      problems.push_back({e.where(), e.message()});
    }
  }
  if (!problems.empty()) throw config::CaseError(std::move(problems));
  return monitors;
}

}  // namespace frazil::app
