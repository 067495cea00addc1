// [mesh]: the built-in 2D channel of the filter case (case.kind = "filter").
// Defaults are the paper's set-up (Marechal et al. 2014 §4, references.md §14);
// read into coupling::FilterCaseParams by src/app/runners/filter.cpp.
#include "core/config_schema.hpp"

namespace frazil::app::schema {

void declare_mesh(config::Schema& schema) {
  auto s = schema.section("mesh", "Built-in 2D channel mesh (quads) with the filter face zone.");
  s.real("length", "m").positive().default_value(0.10).doc("Channel length (flow along +x).");
  s.real("height", "m").positive().default_value(0.025).doc("Channel height (the pipe diameter).");
  s.real("filter_x", "m")
      .positive()
      .default_value(0.05)
      .doc("Position of the ideal filter across the channel; snapped to the nearest grid line.");
  s.integer("nx").min(2).default_value(100).doc("Cells along the channel.");
  s.integer("ny").min(2).default_value(25).doc(
      "Cells across the channel; keep cells larger than the particles (paper §3.2).");
}

}  // namespace frazil::app::schema
