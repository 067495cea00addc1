// [coupling]: the two-way coupling mode.
// Defaults are the paper's set-up (Marechal et al. 2014 §4, references.md §14);
// read into coupling::FilterCaseParams by src/app/runners/filter.cpp.
#include "core/config_schema.hpp"

namespace frazil::app::schema {

void declare_coupling(config::Schema& schema) {
  auto s = schema.section("coupling", "Two-way coupling between the fuel and the particles.");
  s.enumeration("mode", {"consistent", "paper"})
      .default_value("consistent")
      .doc(
          "consistent: one blended drag closure, its reaction is the fluid's only fluid-solid "
          "term; paper: mixture viscosity + Carman-Kozeny sink + single-particle drag (§4.5).");
}

}  // namespace frazil::app::schema
