#pragma once
// A small schema with one key of every type, shared by the config tests.

#include "core/config_schema.hpp"

namespace frazil::config::testing {

inline Schema make_test_schema() {
  Schema schema;
  auto fluid = schema.section("fluid", "Carrier liquid.");
  fluid.real("density", "kg/m^3").positive().default_value(800.0).doc("Liquid density.");
  fluid.real("viscosity", "Pa s").positive().required().doc("Dynamic viscosity.");
  fluid.enumeration("coupling", {"simple", "piso"}).default_value("piso").doc("Coupling.");
  fluid.integer("outer_iterations").min(1).max(100).default_value(3).doc("Outer iterations.");
  fluid.boolean("verbose").default_value(false).doc("Log residuals.");
  fluid.string("note").default_value("").doc("Free text.");
  fluid.real("relaxation", "").greater_than(0.0).max(1.0).default_value(0.7).doc("Relaxation.");
  auto time = schema.section("time", "Time stepping.");
  time.real("end_time", "s").positive().optional().doc("Stop time.");
  time.integer("steps").positive().optional().doc("Step count.");
  time.exactly_one_of({"end_time", "steps"});
  auto injection = schema.section("particles.injection", "Where particles enter.");
  injection.real_array("position", "m").length(3).default_value({0.0, 0.0, 0.0}).doc("Point.");
  injection.real_array("radii", "m").positive().min_length(1).required().doc("Radii.");
  injection.string("label").file_name().default_value("ice").doc("A file-name label.");
  schema.check_declarations();
  return schema;
}

}  // namespace frazil::config::testing
