#include "particles/boundary_interactions.hpp"

#include <string>

#include "core/error.hpp"

namespace frazil::particles {

PlaneInteraction plane_interaction_from_name(std::string_view name) {
  if (name == "block") return PlaneInteraction::block;
  if (name == "escape") return PlaneInteraction::escape;
  if (name == "stick") return PlaneInteraction::stick;
  if (name == "sieve") return PlaneInteraction::sieve;
  throw InputError("unknown particle interaction '" + std::string(name) +
                   "'; valid: block, escape, stick, sieve");
}

std::string_view plane_interaction_name(PlaneInteraction interaction) {
  switch (interaction) {
    case PlaneInteraction::block:
      return "block";
    case PlaneInteraction::escape:
      return "escape";
    case PlaneInteraction::stick:
      return "stick";
    case PlaneInteraction::sieve:
      return "sieve";
  }
  return "unknown";
}

Index mark_escaped(std::span<const Plane> planes, std::span<const Vec3> x,
                   std::span<ParticleState> state) {
  Index n = 0;
  for (std::size_t p = 0; p < x.size(); ++p) {
    if (state[p] != ParticleState::free) continue;
    for (const Plane& pl : planes) {
      if (pl.interaction == PlaneInteraction::escape && plane_distance(pl, x[p]) < 0) {
        state[p] = ParticleState::escaped;
        ++n;
        break;
      }
    }
  }
  return n;
}

Index mark_captured(const contact::ContactRows& rows, std::span<const Real> lambda,
                    std::span<const Real> phi, Real tol, std::span<ParticleState> state,
                    std::span<Vec3> velocity) {
  Index n = 0;
  for (Index c = 0; c < rows.size(); ++c) {
    if (rows.interaction[c] != PlaneInteraction::stick || rows.j[c] != kInvalidIndex) continue;
    const Index p = rows.i[c];
    if (state[p] != ParticleState::free) continue;
    if (lambda[c] > 0 || phi[c] <= tol) {
      state[p] = ParticleState::captured;
      velocity[p].setZero();
      ++n;
    }
  }
  return n;
}

}  // namespace frazil::particles
