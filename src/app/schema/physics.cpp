// [physics]: physical constants shared by the fluid and the particles.
#include "core/config_schema.hpp"

namespace frazil::app::schema {

void declare_physics(config::Schema& schema) {
  auto section =
      schema.section("physics", "Physical constants shared by the fluid and the particles.");
  section.real_array("gravity", "m/s^2")
      .length(3)
      .default_value({0.0, -9.81, 0.0})
      .doc("Gravitational acceleration (x, y, z); 2D cases lie in the x-y plane, so keep z = 0.");
}

}  // namespace frazil::app::schema
