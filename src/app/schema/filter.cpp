// [filter]: the filter medium's own resistance in the filter case (case.kind = "filter"): a
// porous jump on the filter faces (src/fluid/porous_jump.hpp), dp = (mu t/K) u + 1/2 C2 rho t
// u^2. Off by default: the paper's ideal filter (Marechal et al. 2014 §4), which blocks the
// particles and is transparent to the fluid. Read into coupling::FilterCaseParams::filter_medium
// by src/app/runners/filter.cpp.
#include "core/config_schema.hpp"

namespace frazil::app::schema {

void declare_filter(config::Schema& schema) {
  auto s = schema.section(
      "filter",
      "Filter medium resistance of the filter case (optional; default: the paper's ideal "
      "filter, transparent to the fluid). Set medium_permeability and medium_thickness together "
      "to add the medium's Darcy pressure jump (mu t/K) u across the filter faces; needs "
      "fluid.order = 1.");
  s.real("medium_permeability", "m^2")
      .positive()
      .optional()
      .doc("Permeability K of the filter medium (its Darcy jump is mu t u / K).");
  s.real("medium_thickness", "m").positive().optional().doc("Thickness t of the filter medium.");
  s.real("medium_inertial_resistance", "1/m")
      .non_negative()
      .default_value(0.0)
      .doc(
          "Inertial resistance C2 of the medium (Fluent's porous-jump C2): adds "
          "1/2 C2 rho t u^2 to the jump; 0 = Darcy only.");
}

}  // namespace frazil::app::schema
