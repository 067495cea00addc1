#include "particles/contact/contact_problem.hpp"

#include <algorithm>

namespace frazil::particles::contact {

void ContactRows::clear() {
  i.clear();
  j.clear();
  normal.clear();
  gap.clear();
  target_gap.clear();
  key.clear();
  plane.clear();
  face.clear();
  interaction.clear();
}

std::uint64_t pair_key(Index id_a, Index id_b) {
  const auto lo = static_cast<std::uint64_t>(std::min(id_a, id_b));
  const auto hi = static_cast<std::uint64_t>(std::max(id_a, id_b));
  return (lo << 32) | hi;
}
std::uint64_t plane_key(Index id, Index plane) {
  return (static_cast<std::uint64_t>(id) << 32) |
         (0x80000000ULL | static_cast<std::uint64_t>(plane));
}
std::uint64_t face_key(Index id, Index face) {
  return (static_cast<std::uint64_t>(id) << 32) |
         (0xC0000000ULL | static_cast<std::uint64_t>(face));
}

AssemblyReport assemble_problem(const ContactCandidates& cand, std::span<const Index> ids,
                                std::span<const Real> inv_mass, std::span<const Vec3> v_hat,
                                Real dt, Real kappa_r, Real overlap_warn, ContactProblem& out) {
  AssemblyReport rep;
  ContactRows& r = out.rows;
  r.clear();
  auto push = [&](Index i, Index j, const Vec3& n, Real d, std::uint64_t key, Index plane,
                  Index face, PlaneInteraction kind) {
    if (d < -overlap_warn) {
      ++rep.initial_overlaps;
      rep.max_initial_overlap = std::max(rep.max_initial_overlap, -d);
    }
    r.i.push_back(i);
    r.j.push_back(j);
    r.normal.push_back(n);
    r.gap.push_back(d);
    // Overlaps within the tolerance (left by the previous solve) are not relaxed: the
    // constraint phi >= -tol then keeps them within tol.
    r.target_gap.push_back(d < -overlap_warn ? kappa_r * d : d);
    r.key.push_back(key);
    r.plane.push_back(plane);
    r.face.push_back(face);
    r.interaction.push_back(kind);
  };
  for (Index c = 0; c < cand.n_pairs(); ++c) {
    const Index i = cand.pair_i[c], j = cand.pair_j[c];
    if (inv_mass[i] == 0 && inv_mass[j] == 0) continue;
    push(i, j, cand.pair_normal[c], cand.pair_gap[c], pair_key(ids[i], ids[j]), kInvalidIndex,
         kInvalidIndex, PlaneInteraction::block);
  }
  for (const BoundaryContact& b : cand.boundary) {
    if (inv_mass[b.particle] == 0) continue;
    const std::uint64_t key = b.plane != kInvalidIndex ? plane_key(ids[b.particle], b.plane)
                                                       : face_key(ids[b.particle], b.face);
    push(b.particle, kInvalidIndex, b.normal, b.gap, key, b.plane, b.face, b.interaction);
  }
  // Per-particle adjacency (counting sort), so that v(lambda) is a gather without atomics.
  const Index np = static_cast<Index>(v_hat.size());
  out.adj_start.assign(static_cast<std::size_t>(np) + 1, 0);
  for (Index c = 0; c < r.size(); ++c) {
    ++out.adj_start[r.i[c] + 1];
    if (r.j[c] != kInvalidIndex) ++out.adj_start[r.j[c] + 1];
  }
  for (Index p = 0; p < np; ++p) out.adj_start[p + 1] += out.adj_start[p];
  out.adj_row.resize(static_cast<std::size_t>(out.adj_start[np]));
  out.adj_sign.resize(out.adj_row.size());
  std::vector<Index> fill(out.adj_start.begin(), out.adj_start.end() - 1);
  for (Index c = 0; c < r.size(); ++c) {
    const bool pair = r.j[c] != kInvalidIndex;
    Index k = fill[r.i[c]]++;
    out.adj_row[k] = c;
    out.adj_sign[k] = pair ? -1 : 1;
    if (pair) {
      k = fill[r.j[c]]++;
      out.adj_row[k] = c;
      out.adj_sign[k] = 1;
    }
  }
  out.v_hat = v_hat;
  out.inv_mass = inv_mass;
  out.dt = dt;
  return rep;
}

}  // namespace frazil::particles::contact
