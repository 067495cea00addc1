#pragma once
// Boundary interactions applied after the move (method.md §3.7; boundary.hpp):
//   escape  a free particle whose centre is behind an escape plane leaves (state escaped);
//   stick   a free particle in contact with a stick boundary (lambda > 0, or end-of-step
//           gap phi <= tol) is captured: velocity 0, fixed obstacle from then on.
// Block and sieve are pure constraints (rows of the projection problem).

#include <span>

#include "particles/boundary.hpp"
#include "particles/contact/contact_problem.hpp"
#include "particles/particle_store.hpp"

namespace frazil::particles {

// Returns the number of particles marked escaped.
Index mark_escaped(std::span<const Plane> planes, std::span<const Vec3> x,
                   std::span<ParticleState> state);

// Returns the number of particles newly captured (and zeroes their velocity).
Index mark_captured(const contact::ContactRows& rows, std::span<const Real> lambda,
                    std::span<const Real> phi, Real tol, std::span<ParticleState> state,
                    std::span<Vec3> velocity);

}  // namespace frazil::particles
