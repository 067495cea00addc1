// [inlet]: how the filter case feeds the channel: a fixed uniform velocity or a pump curve.
// Read into coupling::FilterCaseParams (pump_curve, pump_relaxation) by
// src/app/runners/filter.cpp; the pump-curve inlet itself is src/fluid/pump_curve_inlet.hpp.
#include "core/config_schema.hpp"

namespace frazil::app::schema {

void declare_inlet(config::Schema& schema) {
  auto s = schema.section(
      "inlet",
      "Inlet of the filter case: fixed velocity, or a pump curve dp(Q) whose operating point "
      "against the current pressure drop sets the uniform inlet velocity each step, so the flow "
      "drops as the filter clogs. Q is per unit depth in 2D (m^2/s).");
  s.enumeration("kind", {"velocity", "pump_curve"})
      .default_value("velocity")
      .doc(
          "velocity: uniform `fluid.inlet_velocity`; pump_curve: a quadratic curve (pump_dp0, "
          "pump_q0) or a table (pump_table_q, pump_table_dp), starting at "
          "`fluid.inlet_velocity`.");
  s.real("pump_dp0", "Pa")
      .positive()
      .optional()
      .doc("Quadratic pump curve dp = pump_dp0 (1 - (Q/pump_q0)^2): shut-off pressure rise.");
  s.real("pump_q0", "m^3/s")
      .positive()
      .optional()
      .doc("Quadratic pump curve: free-delivery flow rate (2D: m^2/s per unit depth).");
  s.real_array("pump_table_q", "m^3/s")
      .non_negative()
      .increasing()
      .min_length(2)
      .optional()
      .doc(
          "Tabulated pump curve: flow rates (2D: m^2/s), increasing; piecewise linear, end "
          "segments extended to Q = 0 and to dp = 0.");
  s.real_array("pump_table_dp", "Pa")
      .min_length(2)
      .optional()
      .doc("Tabulated pump curve: pressure rise at each `pump_table_q`, strictly decreasing.");
  s.real("pump_relaxation", "-")
      .greater_than(0.0)
      .max(1.0)
      .default_value(0.5)
      .doc("Under-relaxation of the flow rate towards the operating point, once per step.");
}

}  // namespace frazil::app::schema
