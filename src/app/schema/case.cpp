// [case]: what the case is and which runner `frazil run` uses.
#include "core/config_schema.hpp"

namespace frazil::app::schema {

void declare_case(config::Schema& schema) {
  auto section = schema.section("case", "What the case is and which runner `frazil run` uses.");
  section.string("name").file_name().required().doc(
      "Name of the case; results go to `results/<name>/` unless `output.directory` or `--out` says "
      "otherwise.");
  section.string("kind").non_empty().required().doc(
      "Which runner executes the case; `frazil run` on an unknown kind lists the available ones.");
  section.string("description").default_value("").doc("Free text: what this case shows.");
}

}  // namespace frazil::app::schema
