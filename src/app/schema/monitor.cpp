// [monitor.<name>]: quantities a fluid run writes to monitors/<name>.csv as it goes
// (src/app/monitors/; columns and units in docs/outputs.md).
#include "core/config_schema.hpp"

namespace frazil::app::schema {

void declare_monitor(config::Schema& schema) {
  auto family = schema.family(
      "monitor",
      "One table per monitor; each writes monitors/<name>.csv with a header row (transient: one "
      "row per written step, `time` in s; steady: one row per written iteration, `time` holding "
      "the iteration, the last row the converged state) and draws its time series.");
  family.common()
      .integer("every_steps")
      .positive()
      .default_value(1)
      .doc("Write a row every this many time steps (steady: iterations), and at the end.");

  auto forces = family.type(
      "forces",
      "Pressure and viscous force of the fluid on patches (per unit depth in 2D), with drag and "
      "lift coefficients cd = 2 F.e_drag / (rho U^2 L) in 2D, / (rho U^2 A) in 3D; columns time, "
      "fx, fy, fz, cd, cl, then the pressure and viscous parts fx_p, fy_p, fz_p, fx_v, fy_v, "
      "fz_v.");
  forces.string_array("patches").min_length(1).required().doc("Patches the force acts on.");
  forces.real("reference_velocity", "m/s").positive().default_value(1.0).doc("U of cd and cl.");
  forces.real("reference_length", "m").positive().optional().doc("2D: L of cd and cl (default 1).");
  forces.real("reference_area", "m^2").positive().optional().doc("3D: A of cd and cl (default 1).");
  forces.real_array("drag_direction", "-")
      .length(3)
      .default_value({1.0, 0.0, 0.0})
      .doc("Direction of the drag (normalised).");
  forces.real_array("lift_direction", "-")
      .length(3)
      .default_value({0.0, 1.0, 0.0})
      .doc("Direction of the lift (normalised).");

  auto dp = family.type(
      "pressure_difference",
      "p(first) - p(second) between two points or between the area-weighted mean pressures of "
      "two patches; columns time, dp.");
  dp.vector_array("points", "m").components(3).optional().doc("Two points [[x, y, z], [x, y, z]].");
  dp.string_array("patches").optional().doc("Two patch names.");
  dp.exactly_one_of({"points", "patches"});

  auto q =
      family.type("flow_rate",
                  "Volume flow rate out through a patch, or through a face zone along its faces' "
                  "orientation (m^3/s; m^2/s per unit depth in 2D); columns time, q.");
  q.string("patch").non_empty().optional().doc("The patch.");
  q.string("zone").non_empty().optional().doc("The face zone.");
  q.exactly_one_of({"patch", "zone"});

  auto probes =
      family.type("probes",
                  "Field values at points (the host cell's value and gradient); columns time, then "
                  "<field>_<i> for each point i, a vector field as its x, y, z components.");
  probes.vector_array("points", "m")
      .components(3)
      .min_length(1)
      .required()
      .doc("Points [[x, y, z], ...].");
  probes.string_array("fields")
      .min_length(1)
      .default_value({"velocity", "pressure"})
      .doc("velocity, pressure, or one component: ux, uy, uz.");

  auto line = family.type(
      "line",
      "Fields sampled along a segment, one file monitors/<name>/<name>_<k>.csv per written time "
      "(columns s, x, y, z, then the fields); with `reference`, the largest difference from a "
      "reference table is logged at the end.");
  line.real_array("start", "m").length(3).required().doc("First end of the segment.");
  line.real_array("end", "m").length(3).required().doc("Second end of the segment.");
  line.integer("points").min(2).default_value(101).doc("Sampling points, ends included.");
  line.string_array("fields")
      .min_length(1)
      .default_value({"ux", "uy", "pressure"})
      .doc("velocity, pressure, or one component: ux, uy, uz.");
  line.string("reference")
      .non_empty()
      .optional()
      .doc(
          "CSV file (relative to the case) with a column `s` (distance from start, m) and a column "
          "per compared field, e.g. Ghia et al.'s cavity centreline.");

  auto stats =
      family.type("field_stats",
                  "Minimum, maximum and volume-weighted mean of a field; columns time, min, "
                  "max, mean.");
  stats.enumeration("field", {"velocity_magnitude", "ux", "uy", "uz", "pressure"})
      .default_value("velocity_magnitude")
      .doc("The field.");

  auto valve = family.type(
      "valve",
      "The state of a valve zone after each step; columns time, open (1 open, 0 shut: the state "
      "decided at the end of that step), pressure_difference (the driving dp it measured, Pa), "
      "flow_rate (through the valve, upstream to downstream; m^3/s, m^2/s per unit depth in 2D). "
      "Every opening and re-seating is logged with its time.");
  valve.string("zone").non_empty().required().doc("The [zone.<name>] of type valve.");

  auto error = family.type(
      "error_norm",
      "L2 (volume-weighted RMS) and max norms of the difference from an exact solution; columns "
      "time, velocity_l2, velocity_l2_relative, velocity_max, pressure_l2, pressure_max.");
  error.expression_array("velocity", "m/s")
      .length(3)
      .required()
      .doc("Exact velocity [ux, uy, uz], formulas of x, y, z, t.");
  error.expression("pressure", "Pa").optional().doc("Exact pressure.");
  error.boolean("pressure_up_to_constant")
      .default_value(false)
      .doc(
          "Compare the pressure after removing the difference of the means (closed domains, "
          "velocity boundary conditions everywhere).");

  auto deposit = family.type(
      "deposit",
      "Coupled cases: the deposit on a filter zone, the particles it holds through contacts; "
      "columns time, captured, captured_mass (kg; per unit depth in 2D), thickness_mean and "
      "thickness_max (m, along the zone's upstream normal; the mean over the whole zone), "
      "covered_fraction, solid_fraction, fuel_fraction (between and inside the particles), "
      "pressure_difference (Pa, upstream minus downstream cells), zone_force (N), then two "
      "columns per size class (size_classes). With output.vtk, deposit_<name>.pvd maps the "
      "thickness over the zone's faces (docs/outputs.md).");
  deposit.string("zone").non_empty().required().doc("The filter zone ([zone.<name>] type filter).");
  const char* classes_doc =
      "Radius edges of the size classes [r0, r1, ...] (strictly increasing; class k is [r_k, "
      "r_k+1), the last one closed, radii outside [r0, rn] not counted), each class adding two "
      "columns named after it in micrometres; default: 5 classes of equal width from the "
      "smallest r_min to the largest r_max of the injectors (one class when they are equal).";
  deposit.real_array("size_classes", "m")
      .min_length(2)
      .positive()
      .increasing()
      .optional()
      .doc(std::string(classes_doc) +
           " Columns captured_r<lo>_<hi>um (the deposit's particles of that class) and "
           "captured_mass_r<lo>_<hi>um (their ice, kg; per unit depth in 2D).");

  auto passage = family.type(
      "passage",
      "Coupled cases: the particles that cross a filter or valve zone (the ice a by-pass valve "
      "lets through, what passes a sieve), counted from each particle's move over a step; "
      "columns time, passed and returned (crossings downstream and back upstream since the "
      "start), passed_mass and returned_mass (their ice, kg; per unit depth in 2D), then two "
      "columns per size class (size_classes).");
  passage.string("zone").non_empty().required().doc("A [zone.<name>] of type filter or valve.");
  passage.real_array("size_classes", "m")
      .min_length(2)
      .positive()
      .increasing()
      .optional()
      .doc(std::string(classes_doc) +
           " Columns passed_r<lo>_<hi>um and passed_mass_r<lo>_<hi>um: the crossings "
           "downstream of that class since the start and their ice (kg; per unit depth in 2D).");
}

}  // namespace frazil::app::schema
