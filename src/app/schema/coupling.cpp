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
  s.enumeration("dilute_drag", {"wen_yu", "di_felice"})
      .default_value("wen_yu")
      .doc(
          "Consistent mode: the drag closure below the packed-bed blend (Wen-Yu, or Di Felice's "
          "voidage function, which reproduces Richardson-Zaki hindered settling; "
          "docs/validation/coupling.md). Not used in paper mode.");
  s.enumeration("interpolation", {"taylor", "mls", "host_cell"})
      .default_value("taylor")
      .doc(
          "Fluid velocity at the particles (method.md §4.3). taylor: first-order Taylor "
          "expansion from the host cell with its least-squares gradient (exact for linear "
          "fields, error O(h^2)); mls: MLS interpolation of degree 2 over the host cell's "
          "cell-centre stencil, anchored on the host value, u_I + u_MLS(x_p) - u_MLS(x_I), so "
          "that the drag sees every cell's own velocity (exact for quadratic fields, error "
          "O(h^3), about 2 us per particle in 2D, docs/performance/coupling.md); host_cell: "
          "the host cell's value.");
}

}  // namespace frazil::app::schema
