#include "particles/contact/contact_forces.hpp"

#include "particles/parallel.hpp"

namespace frazil::particles::contact {

void ContactForceNetwork::clear() {
  id_i.clear();
  id_j.clear();
  plane.clear();
  face.clear();
  force.clear();
  normal.clear();
  point_a.clear();
  point_b.clear();
}

void record_network(const ContactRows& r, std::span<const Real> lambda, std::span<const Index> ids,
                    std::span<const Vec3> x, std::span<const Real> radius,
                    ContactForceNetwork& out) {
  out.clear();
  for (Index c = 0; c < r.size(); ++c) {
    if (!(lambda[c] > 0)) continue;
    const Index i = r.i[c], j = r.j[c];
    out.id_i.push_back(ids[i]);
    out.id_j.push_back(j != kInvalidIndex ? ids[j] : kInvalidIndex);
    out.plane.push_back(r.plane[c]);
    out.face.push_back(r.face[c]);
    out.force.push_back(lambda[c]);
    out.normal.push_back(r.normal[c]);
    out.point_a.push_back(x[i]);
    out.point_b.push_back(j != kInvalidIndex ? x[j] : Vec3(x[i] - radius[i] * r.normal[c]));
  }
}

void particle_contact_forces(const ContactProblem& pb, std::span<const Real> lambda,
                             std::span<Vec3> f) {
  parallel_for(pb.n_particles(), [&](std::ptrdiff_t p) {
    Vec3 s = Vec3::Zero();
    for (Index k = pb.adj_start[p]; k < pb.adj_start[p + 1]; ++k)
      s += (pb.adj_sign[k] * lambda[pb.adj_row[k]]) * pb.rows.normal[pb.adj_row[k]];
    f[p] = s;
  });
}

void plane_reactions(const ContactRows& r, std::span<const Real> lambda, Index n_planes,
                     std::span<Vec3> reaction) {
  for (Index w = 0; w < n_planes; ++w) reaction[w].setZero();
  for (Index c = 0; c < r.size(); ++c)
    if (r.plane[c] != kInvalidIndex) reaction[r.plane[c]] += lambda[c] * r.normal[c];
}

}  // namespace frazil::particles::contact
