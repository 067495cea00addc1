#include "coupling/coupling_params.hpp"

#include <string>

#include "core/error.hpp"

namespace frazil::coupling {

CouplingMode coupling_mode_from_name(std::string_view name) {
  if (name == "consistent") return CouplingMode::consistent;
  if (name == "paper") return CouplingMode::paper;
  throw InputError("unknown coupling mode '" + std::string(name) + "'; valid: consistent, paper");
}

std::string_view coupling_mode_name(CouplingMode mode) {
  return mode == CouplingMode::consistent ? "consistent" : "paper";
}

DiluteDrag dilute_drag_from_name(std::string_view name) {
  if (name == "wen_yu") return DiluteDrag::wen_yu;
  if (name == "di_felice") return DiluteDrag::di_felice;
  throw InputError("unknown dilute drag closure '" + std::string(name) +
                   "'; valid: wen_yu, di_felice");
}

std::string_view dilute_drag_name(DiluteDrag d) {
  return d == DiluteDrag::di_felice ? "di_felice" : "wen_yu";
}

void CouplingParams::validate() const {
  auto fail = [](const std::string& m) { throw InputError("coupling: " + m); };
  if (!(krieger_dougherty_alpha_max > 0 && krieger_dougherty_alpha_max <= 1))
    fail("krieger_dougherty_alpha_max must be in (0, 1]");
  if (!(sink_constant > 0)) fail("sink_constant must be > 0");
  if (mean_diameter < 0) fail("mean_diameter must be >= 0");
  if (max_substeps < 1) fail("max_substeps must be >= 1");
  if (reorder_interval < 0) fail("reorder_interval must be >= 0");
  if (deposition.quadrature_points < 1) fail("deposition.quadrature_points must be >= 1");
  if (deposition.alpha_cap < 0 || deposition.alpha_cap >= 1)
    fail("deposition.alpha_cap must be in [0, 1) (0 = default)");
  if (deposition.smoothing_bandwidth < 0) fail("deposition.smoothing_bandwidth must be >= 0");
}

}  // namespace frazil::coupling
