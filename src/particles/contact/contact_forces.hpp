#pragma once
// Contact forces from the multipliers (method.md §3.4; the paper's eq. 15 with consistent
// signs): lambda_c is the mean normal force over the step. Per-contact arrays for output
// (force network: segment between the centres, or centre to the boundary contact point)
// and resultants (total contact force per particle, reaction on each plane).

#include <span>
#include <vector>

#include "particles/contact/contact_problem.hpp"

namespace frazil::particles::contact {

struct ContactForceNetwork {
  std::vector<Index> id_i, id_j;       // particle ids; id_j = kInvalidIndex for boundary contacts
  std::vector<Index> plane, face;      // boundary contacts
  std::vector<Real> force;             // lambda_c, N (> 0)
  std::vector<Vec3> normal;            // e_c or n_c
  std::vector<Vec3> point_a, point_b;  // segment end points for output
  Index size() const { return static_cast<Index>(force.size()); }
  void clear();
};

// Active contacts (lambda > 0) at the positions x (end of step).
void record_network(const ContactRows& rows, std::span<const Real> lambda,
                    std::span<const Index> ids, std::span<const Vec3> x,
                    std::span<const Real> radius, ContactForceNetwork& out);

// f[p] = sum of contact forces on particle p.
void particle_contact_forces(const ContactProblem& pb, std::span<const Real> lambda,
                             std::span<Vec3> f);

// Force exerted by the boundaries on the particles, summed per plane (size n_planes).
void plane_reactions(const ContactRows& rows, std::span<const Real> lambda, Index n_planes,
                     std::span<Vec3> reaction);

}  // namespace frazil::particles::contact
