// The classic Rhie–Chow form (interpolated HbyA and V/a~, old-time and relaxation parts from the
// stored face fluxes; rhie_chow.hpp). Its converged flux carries an O(h^2) defect that depends on
// dt and the relaxation (docs/validation/fluid.md, Taylor–Green), but across the strong
// Carman–Kozeny jumps of the paper-mode filter case it stays stable where the defect form
// diverges (bisected 2026-12-17: the full paper-mode case diverges near t = 1.1 s with the defect
// form). Kept for that case only, until the defect form handles porous jumps.
#include "fluid/rhie_chow.hpp"

namespace frazil::fluid {

void predict_face_fluxes_classic(const mesh::Mesh& mesh, const FvGeometry& g, Real rho,
                                 const MomentumSystem& sys, const FluidState& st,
                                 const VectorField& h, FaceFluxPrediction& out) {
  const Index nf = mesh.n_faces();
  const Index ni = mesh.n_internal_faces();
  const Real relax = 1.0 - sys.alpha;
  const bool transient = sys.time.dt > 0.0;
  out.flux.assign(static_cast<std::size_t>(nf), 0.0);
  out.p_coeff.assign(static_cast<std::size_t>(nf), 0.0);
  out.d_face.assign(static_cast<std::size_t>(nf), 0.0);
  auto cell_d = [&](Index c) { return mesh.cell_volume(c) / sys.a_tilde[c]; };
  auto cell_ct = [&](Index c) { return sys.time_coeff[c] / sys.a_tilde[c]; };
  auto old_part = [&](Index f, Real ct) {
    if (!transient) return 0.0;
    Real v = sys.time.beta1 * st.flux_old[f];
    if (sys.time.beta2 != 0.0) v += sys.time.beta2 * st.flux_old2[f];
    return ct * v;
  };
  for (Index f = 0; f < ni; ++f) {
    const Index P = mesh.owner(f), N = mesh.neighbour(f);
    const Real w = g.weight[f];
    const Vec3& s = mesh.face_area_vector(f);
    const Vec3 hP = h.at(P), hN = h.at(N);
    const Vec3 hf = w * hP + (1.0 - w) * hN;
    const Real df = w * cell_d(P) + (1.0 - w) * cell_d(N);
    const Real ct = w * cell_ct(P) + (1.0 - w) * cell_ct(N);
    const Vec3 gp = w * st.grad_p[P] + (1.0 - w) * st.grad_p[N];
    out.d_face[f] = df;
    out.p_coeff[f] = rho * df * g.coeff[f];
    out.flux[f] = rho * hf.dot(s) + relax * st.flux_prev_iter[f] + old_part(f, ct) -
                  out.p_coeff[f] * (st.p[N] - st.p[P]) - rho * df * gp.dot(g.t_vec[f]);
  }
  for (Index f = ni; f < nf; ++f) {
    const auto fb = static_cast<std::size_t>(f - ni);
    const Index P = mesh.owner(f);
    const Vec3& s = mesh.face_area_vector(f);
    switch (st.boundary.velocity_kind[fb]) {
      case FaceVelocityBc::dirichlet:
        out.flux[f] = rho * st.boundary.velocity[fb].dot(s);
        break;
      case FaceVelocityBc::symmetry:
        out.flux[f] = 0.0;
        break;
      case FaceVelocityBc::zero_gradient: {
        const Real df = cell_d(P);
        out.d_face[f] = df;
        const Real pb = st.boundary.pressure_fixed[fb] ? st.boundary.pressure[fb]
                                                       : st.p[P] + st.grad_p[P].dot(g.r_owner[f]);
        out.p_coeff[f] = st.boundary.pressure_fixed[fb] ? rho * df * g.coeff[f] : 0.0;
        out.flux[f] = rho * h.at(P).dot(s) + relax * st.flux_prev_iter[f] +
                      old_part(f, cell_ct(P)) - rho * df * g.coeff[f] * (pb - st.p[P]) -
                      rho * df * st.grad_p[P].dot(g.t_vec[f]);
        break;
      }
    }
  }
}

}  // namespace frazil::fluid
