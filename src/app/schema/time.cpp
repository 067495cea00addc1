// [time]: the time step and when the run stops.
#include "core/config_schema.hpp"

namespace frazil::app::schema {

void declare_time(config::Schema& schema) {
  auto section = schema.section("time", "Time stepping: the step size and when the run stops.");
  section.real("dt", "s").positive().required().doc(
      "Time step of the coupled fluid-particle step.");
  section.real("end_time", "s").positive().optional().doc("Simulated time at which the run stops.");
  section.integer("steps").positive().optional().doc("Number of time steps to run.");
  section.exactly_one_of({"end_time", "steps"});
}

}  // namespace frazil::app::schema
