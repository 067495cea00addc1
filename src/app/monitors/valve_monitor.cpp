#include "app/monitors/valve_monitor.hpp"

#include <fmt/format.h>

namespace frazil::app {
namespace {

class ValveMonitor : public SeriesMonitor {
 public:
  ValveMonitor(const config::ResolvedTable& t, const fluid::Valve& valve, int dim)
      : SeriesMonitor(t.name(), t.get_int("every_steps")),
        valve_(valve),
        flow_unit_(dim == 2 ? "m^2/s" : "m^3/s") {}
  std::vector<std::string> columns() const override {
    return {"open", "pressure_difference", "flow_rate"};
  }
  std::vector<std::string> units() const override { return {"-", "Pa", flow_unit_}; }
  std::vector<double> values(const fluid::FluidSolver&) override {
    return {valve_.is_open() ? 1.0 : 0.0, valve_.pressure_difference(), valve_.flow_rate()};
  }
  std::string report(const fluid::FluidSolver&) const override {
    std::vector<std::string> events;
    for (const fluid::ValveEvent& e : valve_.events())
      events.push_back(
          fmt::format("{} at t = {:.6g} s", e.opened ? "opened" : "re-seated", e.time));
    return fmt::format("monitor {}: valve {} is {} (dp = {:.6g} Pa, q = {:.6g} {}); {}", name(),
                       valve_.name(), valve_.is_open() ? "open" : "shut",
                       valve_.pressure_difference(), valve_.flow_rate(), flow_unit_,
                       events.empty() ? std::string("it never opened")
                                      : fmt::format("{}", fmt::join(events, ", ")));
  }

 private:
  const fluid::Valve& valve_;
  std::string flow_unit_;
};

}  // namespace

std::unique_ptr<Monitor> make_valve_monitor(const config::ResolvedTable& t,
                                            const std::vector<const fluid::Valve*>& valves,
                                            int dim) {
  const std::string& zone = t.get_string("zone");
  std::vector<std::string> names;
  for (const fluid::Valve* v : valves) {
    if (v->name() == zone) return std::make_unique<ValveMonitor>(t, *v, dim);
    names.push_back(v->name());
  }
  throw t.error_at("zone", fmt::format("'{}' is not a valve zone of the case (valves: {})", zone,
                                       names.empty() ? std::string("none")
                                                     : fmt::format("{}", fmt::join(names, ", "))));
}

}  // namespace frazil::app
