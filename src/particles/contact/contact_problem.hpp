#pragma once
// The velocity-projection problem of one step (method.md §3.4), matrix-free.
//
// Rows c of G: a pair (i, j) with unit normal e_c = (x_j - x_i)/|x_j - x_i| has -e_c at i
// and +e_c at j; a boundary row has n_c at i (n_c from the boundary towards the centre).
// Linearised non-overlap at t^(n+1):
//   phi_c(v) = D'_c + dt (v_j - v_i).e_c >= 0   (pair),   D'_c + dt v_i.n_c >= 0 (boundary)
// with D'_c = D_c, or kappa_r D_c for an overlap D_c < -tol (Baumgarte-like target
// phi >= (1 - kappa_r) D_c: 20 % of the overlap recovered per step by default).
// KKT: v = v^ + dt M~^-1 G^T lambda, lambda >= 0, phi(v) >= 0, lambda.phi = 0; lambda_c is the
// mean normal contact force (N): +lambda e_c on j, -lambda e_c on i, +lambda n_c on a
// boundary particle. M~ holds the effective contact masses (§3.1); fixed (captured)
// particles have inverse mass 0 and rows between two fixed bodies are dropped.
// Warm-start keys: ordered id pair (min << 32 | max); id << 32 | 2^31 | plane;
// id << 32 | 2^31 + 2^30 | face.

#include <cstdint>
#include <span>
#include <vector>

#include "particles/neighbour/candidates.hpp"

namespace frazil::particles::contact {

struct ContactRows {
  std::vector<Index> i, j;  // j = kInvalidIndex for a boundary row
  std::vector<Vec3> normal;
  std::vector<Real> gap;         // D_c at t^n
  std::vector<Real> target_gap;  // D'_c
  std::vector<std::uint64_t> key;
  std::vector<Index> plane, face;  // boundary rows (else kInvalidIndex)
  std::vector<PlaneInteraction> interaction;
  Index size() const { return static_cast<Index>(i.size()); }
  void clear();
};

struct ContactProblem {
  ContactRows rows;
  // Per-particle CSR list of rows and the sign s such that the force of row r on the
  // particle is s lambda_r normal_r.
  std::vector<Index> adj_start, adj_row;
  std::vector<Real> adj_sign;
  std::span<const Vec3> v_hat;
  std::span<const Real> inv_mass;
  Real dt = 0;
  Index n_particles() const { return static_cast<Index>(v_hat.size()); }
  Index n_rows() const { return rows.size(); }
};

struct AssemblyReport {
  Index initial_overlaps = 0;  // rows with D_c < -overlap_warn (counted, relaxed)
  Real max_initial_overlap = 0;
};

std::uint64_t pair_key(Index id_a, Index id_b);
std::uint64_t plane_key(Index id, Index plane);
std::uint64_t face_key(Index id, Index face);

AssemblyReport assemble_problem(const ContactCandidates& candidates, std::span<const Index> ids,
                                std::span<const Real> inv_mass, std::span<const Vec3> v_hat,
                                Real dt, Real kappa_r, Real overlap_warn, ContactProblem& out);

}  // namespace frazil::particles::contact
