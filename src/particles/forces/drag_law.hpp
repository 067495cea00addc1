#pragma once
// Drag-law selection (registry by name, chosen once per batch; architecture.md) and the
// batch evaluation of the linear drag coefficients k_p over all particles.
// Names = case-file values: none, paper, schiller_naumann, di_felice.

#include <span>
#include <string>
#include <string_view>

#include "particles/fluid_provider.hpp"

namespace frazil::particles {

enum class DragLaw { none, paper, schiller_naumann, di_felice };

// Throws InputError listing the valid names.
DragLaw drag_law_from_name(std::string_view name);
std::string_view drag_law_name(DragLaw law);

// k[p] for every particle p from its slip |u - v| with the fluid sample. `k_cap[p]` (may be
// empty) is the paper law's cap; ignored by the other laws.
void drag_coefficients(DragLaw law, std::span<const Real> radius, std::span<const Vec3> velocity,
                       std::span<const FluidSample> fluid, Real rho_fluid,
                       std::span<const Real> k_cap, std::span<Real> k);

}  // namespace frazil::particles
