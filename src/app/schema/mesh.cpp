// [mesh]: the built-in 2D channel of the filter case (case.kind = "filter") and of the
// fluid-only kinds (cavity, channel, kovasznay; channel with nz > 0 is a 3D box).
// Defaults are the paper's set-up (Marechal et al. 2014 §4, references.md §14);
// read into coupling::FilterCaseParams by src/app/runners/filter.cpp.
#include "core/config_schema.hpp"

namespace frazil::app::schema {

void declare_mesh(config::Schema& schema) {
  auto s = schema.section(
      "mesh",
      "Built-in mesh: 2D channel of quads (filter case: with the filter face zone), or a 3D box "
      "of hexahedra for kind channel with nz > 0.");
  s.real("length", "m").positive().default_value(0.10).doc("Channel length (flow along +x).");
  s.real("height", "m").positive().default_value(0.025).doc("Channel height (the pipe diameter).");
  s.real("filter_x", "m")
      .positive()
      .default_value(0.05)
      .doc("Position of the ideal filter across the channel; snapped to the nearest grid line.");
  s.real("width", "m")
      .positive()
      .default_value(0.025)
      .doc("3D channel (kind channel with mesh.nz > 0): extent along z.");
  s.integer("nx").min(2).default_value(100).doc("Cells along the channel.");
  s.integer("ny").min(2).default_value(25).doc(
      "Cells across the channel; keep cells larger than the particles (paper §3.2).");
  s.integer("nz").non_negative().default_value(0).doc(
      "Cells along z: 0 for a 2D mesh; > 0 makes kind channel a 3D box (hexahedra).");
}

}  // namespace frazil::app::schema
