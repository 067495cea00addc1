#include "app/case_schema.hpp"

// How to add a section (mesh, fluid, particles, coupling, ...):
//
//  1. Write src/app/schema/<section>.cpp with one function that declares it:
//
//       #include "core/config_schema.hpp"
//       namespace frazil::app::schema {
//       void declare_fluid(config::Schema& schema) {
//         auto fluid = schema.section("fluid", "Carrier liquid (jet fuel) properties.");
//         fluid.real("density", "kg/m^3").positive().default_value(800.0).doc("Liquid density.");
//       }
//       }  // namespace frazil::app::schema
//
//     (src/app/CMakeLists.txt picks up every file of src/app/schema/ by itself.)
//  2. Add its name to the two lists below, at the place it should appear in
//     docs/case-format.md.
//  3. Regenerate the doc (the test_app_case_format test fails until you do):
//       build/release/src/app/frazil schema --markdown > docs/case-format.md
//
// app/ then reads the values (config::ResolvedConfig::get_real("fluid.density"), ...) into the
// module's own parameter struct; the module never sees TOML.

namespace frazil::app {

namespace schema {
void declare_case(config::Schema& schema);
void declare_time(config::Schema& schema);
void declare_output(config::Schema& schema);
void declare_physics(config::Schema& schema);
void declare_mesh(config::Schema& schema);
void declare_fluid(config::Schema& schema);
void declare_inlet(config::Schema& schema);
void declare_filter(config::Schema& schema);
void declare_boundary(config::Schema& schema);
void declare_particles(config::Schema& schema);
void declare_injection(config::Schema& schema);
void declare_injector(config::Schema& schema);
void declare_coupling(config::Schema& schema);
void declare_initial(config::Schema& schema);
void declare_zone(config::Schema& schema);
void declare_monitor(config::Schema& schema);
void declare_constants(config::Schema& schema);
}  // namespace schema

config::Schema build_case_schema() {
  config::Schema result;
  using Declare = void (*)(config::Schema&);
  for (const Declare declare : {
           &schema::declare_case,
           &schema::declare_time,
           &schema::declare_output,
           &schema::declare_physics,
           &schema::declare_mesh,
           &schema::declare_fluid,
           &schema::declare_inlet,
           &schema::declare_initial,
           &schema::declare_constants,
           &schema::declare_filter,
           &schema::declare_particles,
           &schema::declare_injection,
           &schema::declare_coupling,
           &schema::declare_boundary,
           &schema::declare_zone,
           &schema::declare_injector,
           &schema::declare_monitor,
       }) {
    declare(result);
  }
  result.check_declarations();
  return result;
}

const config::Schema& case_schema() {
  static const config::Schema schema = build_case_schema();
  return schema;
}

}  // namespace frazil::app
