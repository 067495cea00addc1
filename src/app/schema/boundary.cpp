// [boundary.<patch>]: one boundary condition per mesh patch, by the patch's own name
// (src/fluid/boundary_conditions.hpp; set up in src/app/setup/boundary_setup.cpp). Values are
// numbers or formulas of x, y, z (m) and t (s) (src/core/expression.hpp). `particles` is read by
// the coupled solver only (src/app/setup/coupled_setup.cpp).
#include "core/config_schema.hpp"

namespace frazil::app::schema {

void declare_boundary(config::Schema& schema) {
  auto family = schema.family(
      "boundary",
      "One table per patch of the mesh, named as the patch (quote names with spaces or dots: "
      "[boundary.\"wall 2\"]); every patch needs exactly one. Vector values are [x, y, z] "
      "components, each a number or a formula of x, y, z (m) and t (s) in a string, e.g. "
      "\"4*0.3*y*(0.41-y)/0.41^2\"; `pi` is defined.");
  family.common()
      .enumeration("particles", {"escape", "block", "stick"})
      .optional()
      .doc(
          "Coupled cases: what the patch does to the particles: escape (they leave through it), "
          "block (a wall they rest against) or stick (they stay where they touch it). Default: "
          "escape on inlets and outlets, block on walls, slip and symmetry patches.");
  auto inlet = family.type("velocity_inlet",
                           "Fixed velocity; the pressure has zero normal gradient. Give the "
                           "velocity vector, or a mean normal speed with a profile.");
  inlet.expression_array("velocity", "m/s")
      .length(3)
      .optional()
      .doc("Velocity on the patch, [ux, uy, uz].");
  inlet.real("mean_speed", "m/s")
      .positive()
      .optional()
      .doc("Mean speed into the domain, along the patch's inward normal.");
  inlet.enumeration("profile", {"uniform", "parabolic"})
      .default_value("uniform")
      .doc(
          "With mean_speed: uniform, or parabolic, the fully developed laminar profile of a plane "
          "channel (a straight 2D patch), a circular pipe (a flat disk) or a rectangular duct (a "
          "flat rectangle).");
  inlet.exactly_one_of({"velocity", "mean_speed"});
  auto outlet = family.type("pressure_outlet",
                            "Fixed static pressure; the velocity has zero normal gradient.");
  outlet.expression("pressure", "Pa").default_value(0.0).doc("Static pressure on the patch.");
  auto pressure_inlet = family.type(
      "pressure_inlet",
      "Fixed pressure, the velocity with zero normal gradient: with a pressure outlet it drives "
      "the flow by a fixed pressure difference. The static pressure, or with `total = true` the "
      "total pressure p0 of a tank: the static pressure on the patch is then p0 - rho |u|^2 / 2 "
      "where the flow enters (p0 where it leaves), updated from the velocity at every outer "
      "iteration.");
  pressure_inlet.expression("pressure", "Pa")
      .required()
      .doc("Static pressure on the patch, or the total pressure p0 with `total = true`.");
  pressure_inlet.boolean("total").default_value(false).doc(
      "`pressure` is the total pressure p0 = p + rho |u|^2 / 2 of the inflow.");
  auto pump = family.type(
      "pump_inlet",
      "Uniform inflow at the operating point of a pump against the system (transient runs): "
      "each step the flow rate Q moves towards the pump curve's intersection with the "
      "system's resistance (pressure drop from this patch to `outlet` over Q), so the flow "
      "falls as the system clogs. Give the quadratic curve dp = dp0 (1 - (Q/Q0)^2) or a table. "
      "Q in m^3/s (m^2/s per unit depth in 2D).");
  pump.string("outlet").non_empty().required().doc(
      "The patch the system's pressure drop is measured to.");
  pump.real("pump_dp0", "Pa").positive().optional().doc("Quadratic curve: shut-off pressure rise.");
  pump.real("pump_q0", "m^3/s")
      .positive()
      .optional()
      .doc("Quadratic curve: free delivery (m^2/s in 2D).");
  pump.real_array("table_q", "m^3/s")
      .non_negative()
      .increasing()
      .optional()
      .doc("Table: flow rates, increasing (m^2/s in 2D).");
  pump.real_array("table_dp", "Pa").optional().doc("Table: pressure rises, decreasing.");
  pump.real("relaxation", "-")
      .greater_than(0.0)
      .max(1.0)
      .default_value(0.5)
      .doc("Under-relaxation of the operating point, per step.");
  pump.real("initial_flow_rate", "m^3/s")
      .positive()
      .optional()
      .doc("Flow rate of the first step (default the free delivery; m^2/s in 2D).");
  auto wall = family.type("wall", "No-slip wall, or a wall moving tangentially.");
  wall.expression_array("velocity", "m/s")
      .length(3)
      .optional()
      .doc("Wall velocity [ux, uy, uz] (a moving lid); default at rest.");
  family.type("slip", "Free-slip wall: no flow through it, no shear along it (as symmetry).");
  family.type("symmetry", "Symmetry plane: zero normal velocity, zero normal gradients.");
}

}  // namespace frazil::app::schema
