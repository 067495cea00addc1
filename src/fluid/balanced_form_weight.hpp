#pragma once
// Where the cell velocities are rebuilt in the balanced form rather than from the full face
// fluxes (FluidParams::cell_velocity_from_fluxes; method.md §2.3, "Cell velocities from the face
// fluxes"). Per cell
//
//   sigma_c = (s_c + V_c S_p,c / alpha) / a~_c,     w_c = (1 - max(sigma_c, max_nb sigma_nb))^k,
//
// sigma the share of the relaxed momentum diagonal that the resistances hold (s_c the porous
// sink, S_p the implicit particle-drag coefficient), the max over the cell and its face
// neighbours. w = 1 in clear fluid, w -> 0 in a deposit and in the cells beside it, where the
// diagonal jumps and HbyA is not the velocity the face fluxes carry (the jets of
// docs/validation/coupling.md §7.4); a particle in flight (sigma of a few 1e-3) leaves w near 1.
// The balanced part's velocity error there grows like sigma times the cell's velocity, so the
// part left in the cell is at most max sigma (1 - sigma)^k = k^k / (k + 1)^(k + 1), 2.1 % for
// k = 16 (measured on the short filter case: column-sum error 0.10 with k = 1, 0.031 with 4,
// 0.0065 with 16; docs/validation/coupling.md §7.4).

#include <span>
#include <vector>

#include "core/types.hpp"
#include "fluid/momentum_predictor.hpp"
#include "mesh/mesh.hpp"

namespace frazil::fluid {

inline constexpr Real kBalancedFormExponent = 16.0;

// w per cell in [0, 1]; source_implicit: S_p per cell [kg/(m^3 s)].
std::vector<Real> balanced_form_weight(const mesh::Mesh& mesh, const MomentumSystem& sys,
                                       std::span<const Real> source_implicit);

}  // namespace frazil::fluid
