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
  s.enumeration("closure_solid_fraction", {"auto", "area", "mapped"})
      .default_value("auto")
      .doc(
          "Solid fraction the 2D closures see (method.md §4.2). area: the 2D area fraction "
          "alpha_2D itself; mapped: alpha_3D = 0.8574 alpha_2D^1.5 (the packing of the 2D disks "
          "read as spheres); auto: mapped in consistent mode, area in paper mode (the paper used "
          "alpha_2D). Not used in 3D.");
  s.integer("stall_steps")
      .min(0)
      .default_value(50)
      .doc(
          "Stop the run (exit code 1, results kept up to that step) after this many consecutive "
          "stalled steps: SIMPLE ended at fluid.max_outer_iterations with a normalised residual "
          "above stall_residual_factor x fluid.outer_tolerance, or the contact solver ended at "
          "its iteration cap unconverged. A runaway stops the run at once: 3 consecutive "
          "unconverged steps whose largest residual grows at each step, by 100x in all, to above "
          "that limit. 0: never stop. The default lets the consistent demo's slow late steps "
          "(758 consecutive steps at the cap, residuals < 2 x tolerance) run.");
  s.real("stall_residual_factor", "-")
      .min(1.0)
      .default_value(10.0)
      .doc(
          "A SIMPLE step at its outer-iteration cap counts as stalled only when its largest "
          "normalised residual exceeds this factor times fluid.outer_tolerance (>= 1).");
}

}  // namespace frazil::app::schema
