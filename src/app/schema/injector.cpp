// [injector.<name>]: ice particles released through a patch of any mesh (coupled cases; read by
// src/app/setup/coupled_setup.cpp into coupling::InjectionParams). Several may be given.
#include "app/schema/release_keys.hpp"

namespace frazil::app::schema {

void declare_injector(config::Schema& schema) {
  auto family = schema.family(
      "injector",
      "Coupled cases on any mesh: one table per release of ice particles, each through a patch "
      "of the mesh, at a concentration of that patch's inflow or at a mass flow that follows a "
      "table in time (a snow-shower pulse).");
  auto patch = family.type(
      "patch",
      "Particles start at area-weighted random points of the patch, r + U(0, depth) inside it "
      "and at least r from its rim, with the local fluid velocity.");
  patch.string("patch").non_empty().required().doc("The patch the particles enter through.");
  patch.real("concentration_ppm", "ppm")
      .positive()
      .max(1e5)
      .optional()
      .doc("Ice volume (1 - porosity) V_p per volume of fluid entering through the patch.");
  patch.real_array("mass_flow_time", "s")
      .non_negative()
      .increasing()
      .optional()
      .doc("Times of the mass-flow table (with mass_flow).");
  patch.real_array("mass_flow", "kg/s")
      .non_negative()
      .optional()
      .doc(
          "Ice mass flow at mass_flow_time (kg/s; per unit depth in 2D), linear in between and "
          "0 outside the table.");
  patch.exactly_one_of({"concentration_ppm", "mass_flow"});
  patch.real("depth", "m")
      .positive()
      .default_value(1e-3)
      .doc("Depth of the layer inside the patch where the particles start.");
  declare_release_keys(patch);
  patch.integer("seed").non_negative().optional().doc(
      "Seed of the random positions and radii (default 20140401 + the injector's rank among the "
      "[injector] tables): the same seed gives the same run, bit for bit.");
}

}  // namespace frazil::app::schema
