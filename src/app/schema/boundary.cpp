// [boundary]: boundary conditions of the fluid-only case kinds (cavity, channel, kovasznay).
// The schema has no per-patch sections ([boundary.<patch>]), so each kind has a fixed set of
// patches and these keys set their values (src/app/runners/fluid_kinds.cpp):
//   cavity     walls inlet, outlet, bottom (no-slip) and the lid `top` moving at lid_speed
//   channel    inlet (inlet_profile, inlet_mean_speed), outlet (outlet_pressure), no-slip walls
//   kovasznay  the exact velocity on all four sides (nothing to set)
// The filter case takes its inlet from [fluid] and [inlet] instead.
#include "core/config_schema.hpp"

namespace frazil::app::schema {

void declare_boundary(config::Schema& schema) {
  auto s = schema.section(
      "boundary",
      "Boundary conditions of the fluid-only kinds: cavity (lid = patch `top`, other sides "
      "no-slip), channel (velocity inlet, pressure outlet, no-slip walls), kovasznay (exact "
      "velocity on every side).");
  s.real("lid_speed", "m/s").default_value(1.0).doc("cavity: tangential speed of the lid (+x).");
  s.enumeration("inlet_profile", {"parabolic", "uniform"})
      .default_value("parabolic")
      .doc("channel: inlet velocity profile (parabolic: the fully developed laminar one).");
  s.real("inlet_mean_speed", "m/s")
      .positive()
      .default_value(1.0)
      .doc("channel: mean normal speed through the inlet.");
  s.real("outlet_pressure", "Pa").default_value(0.0).doc("channel: static pressure at the outlet.");
}

}  // namespace frazil::app::schema
