#pragma once
// [monitor.<name>] type = "valve": the state of a valve zone (fluid/valve.hpp) after every
// written step: columns time, open (1 open, 0 shut: the state decided at the end of that step,
// which applies from the next step on), pressure_difference (the driving dp the valve measured
// then, Pa) and flow_rate (through the valve from upstream to downstream during that step,
// m^3/s; m^2/s per unit depth in 2D). At the end it logs every opening and re-seating with its
// time.

#include <memory>
#include <vector>

#include "app/monitors/monitor.hpp"
#include "core/resolved_config.hpp"
#include "fluid/valve.hpp"

namespace frazil::app {

// Throws InputError at `zone` when no valve of `valves` has that name. The valve must outlive
// the monitor.
std::unique_ptr<Monitor> make_valve_monitor(const config::ResolvedTable& table,
                                            const std::vector<const fluid::Valve*>& valves,
                                            int dim);

}  // namespace frazil::app
