#include "fluid/rhie_chow.hpp"

namespace frazil::fluid {

void predict_face_fluxes(const mesh::Mesh& mesh, const FvGeometry& g, Real rho,
                         const MomentumSystem& sys, const FluidState& st, const VectorField& h,
                         FaceFluxPrediction& out, std::span<const Real> pressure_jump,
                         const GradientField* momentum_grad_p) {
  const GradientField& grad_p = momentum_grad_p != nullptr ? *momentum_grad_p : st.grad_p;
  // With the momentum equation's own gradient G (header), G cancels with the E_f part of the
  // pressure term and the T_f part takes the least-squares grad p, so that no part of G reaches
  // the flux through T_f. Faces whose T_f is round-off count as orthogonal (and keep their bits).
  const bool own_gradient = momentum_grad_p != nullptr;
  auto non_orthogonal = [&](Index f) {
    return g.t_vec[f].squaredNorm() > 1e-20 * mesh.face_area_vector(f).squaredNorm();
  };
  const Index nc = mesh.n_cells();
  const Index nf = mesh.n_faces();
  const Index ni = mesh.n_internal_faces();
  const int dim = mesh.dim();
  const Real relax = 1.0 - sys.alpha;
  const bool transient = sys.time.dt > 0.0;
  const bool two_levels = transient && sys.time.beta2 != 0.0;
  const bool high_order_p = !pressure_jump.empty();  // method.md §1.11 jump form (header)
  out.flux.assign(static_cast<std::size_t>(nf), 0.0);
  out.p_coeff.assign(static_cast<std::size_t>(nf), 0.0);
  out.d_face.assign(static_cast<std::size_t>(nf), 0.0);
  const bool split = out.want_flux_without_pressure;
  if (split) out.flux_without_pressure.assign(static_cast<std::size_t>(nf), 0.0);

  // Predictor velocity u* = HbyA - (V/a~_i) grad p (all parts of H, per component diagonal).
  // u_pressure: its part -(V/a~_i) grad p, kept apart for F^H.
  std::vector<Vec3> ustar(static_cast<std::size_t>(nc), Vec3::Zero());
  std::vector<Vec3> u_pressure(static_cast<std::size_t>(nc), Vec3::Zero());
  for (Index c = 0; c < nc; ++c) {
    for (int i = 0; i < dim; ++i) {
      const Real ad = sys.diag(i, c);
      u_pressure[c][i] = -mesh.cell_volume(c) / ad * grad_p[c][i];
      ustar[c][i] = h[i][c] + (sys.rhs_time[i][c] + sys.rhs_relax[i][c]) / ad + u_pressure[c][i];
    }
  }
  // Owner weight of the velocity interpolation across a porous-sink jump (method.md §2.3;
  // docs/validation/coupling.md §7.1): w a'_P / (w a'_P + (1 - w) a'_N), a'_c = b_f + s_c with
  // s_c the porous part of a~ and b_f the interpolated rest of a~. It interpolates a' u* rather
  // than u*, so the clear side of a face next to a nearly shut cell no longer pushes half its
  // velocity into it (a flux only an O(s/a~) pressure jump could cancel). The geometric weight
  // where the porous sink is the same on both sides (and wherever there is none).
  const bool porous = sys.porous_sink.size() == static_cast<std::size_t>(nc);
  auto sink_weight = [&](Index f) {
    const Real w = g.weight[f];
    if (!porous) return w;
    const Index P = mesh.owner(f), N = mesh.neighbour(f);
    const Real sP = sys.porous_sink[P], sN = sys.porous_sink[N];
    if (sP == sN) return w;
    const Real b_f = w * (sys.a_tilde[P] - sP) + (1.0 - w) * (sys.a_tilde[N] - sN);
    const Real aP = b_f + sP, aN = b_f + sN;
    return w * aP / (w * aP + (1.0 - w) * aN);
  };
  // Defect of a stored level: F_f - rho u_f . S_f (u_f with the same weight as u*_f).
  auto defect = [&](Index f, const std::vector<Real>& flux, const VectorField& u) {
    const Vec3& s = mesh.face_area_vector(f);
    const Index P = mesh.owner(f);
    Vec3 uf = u.at(P);
    if (f < ni) {
      const Real w = sink_weight(f);
      uf = w * uf + (1.0 - w) * u.at(mesh.neighbour(f));
    }
    return flux[f] - rho * uf.dot(s);
  };
  // Relaxation and old-time parts: (1 - alpha) delta^(m-1) + c_f (beta1 delta^n + beta2 ...).
  auto memory = [&](Index f, Real ct) {
    Real v = relax != 0.0 ? relax * defect(f, st.flux_prev_iter, st.u_prev_iter) : 0.0;
    if (transient) {
      Real t = sys.time.beta1 * defect(f, st.flux_old, st.u_old);
      if (two_levels) t += sys.time.beta2 * defect(f, st.flux_old2, st.u_old2);
      v += ct * t;
    }
    return v;
  };

  for (Index f = 0; f < ni; ++f) {
    const Index P = mesh.owner(f), N = mesh.neighbour(f);
    const Real w = g.weight[f];
    const Vec3& s = mesh.face_area_vector(f);
    const Real ws = sink_weight(f);
    const Vec3 uf = ws * ustar[P] + (1.0 - ws) * ustar[N];
    const Real a_f = w * sys.a_tilde[P] + (1.0 - w) * sys.a_tilde[N];
    const Real v_f = w * mesh.cell_volume(P) + (1.0 - w) * mesh.cell_volume(N);
    const Real tc_f = w * sys.time_coeff[P] + (1.0 - w) * sys.time_coeff[N];
    const Real df = v_f / a_f;
    const Vec3 gp = w * grad_p[P] + (1.0 - w) * grad_p[N];
    const Vec3 e = s - g.t_vec[f];  // E_f = |S|^2/(d.S) d
    out.d_face[f] = df;
    out.p_coeff[f] = rho * df * g.coeff[f];
    Real pressure_terms = 0.0;  // for F^H
    if (high_order_p) {
      out.flux[f] = rho * uf.dot(s) - out.p_coeff[f] * pressure_jump[f] + memory(f, tc_f / a_f);
      pressure_terms = -out.p_coeff[f] * pressure_jump[f];
    } else {
      Real gp_e = gp.dot(e);
      if (own_gradient && non_orthogonal(f))
        gp_e += (gp - (w * st.grad_p[P] + (1.0 - w) * st.grad_p[N])).dot(g.t_vec[f]);
      out.flux[f] = rho * uf.dot(s) - out.p_coeff[f] * (st.p[N] - st.p[P]) + rho * df * gp_e +
                    memory(f, tc_f / a_f);
      pressure_terms = rho * df * gp_e - out.p_coeff[f] * (st.p[N] - st.p[P]);
    }
    if (split) pressure_terms += rho * (ws * u_pressure[P] + (1.0 - ws) * u_pressure[N]).dot(s);
    // Face-velocity corrections (header): skewness, x'_f -> x_f with the interpolated gradient,
    // and at order 1 the Hermite term -1/2 w (1 - w) (grad u_N - grad u_P) . d; both added with
    // kappa_f = (alpha a~_f - beta0 (rho V/dt)_f)/a~_f = a0_f/a~_f so that the converged defect
    // stays -rho (V_f/a0_f)[...] + rho u_corr . S, free of alpha and dt.
    const Vec3& skew = g.skew[f];
    const bool skewed = skew.x() != 0.0 || skew.y() != 0.0 || skew.z() != 0.0;
    const bool face_mean = sys.hermite_face_velocity && !st.face_mean_u.empty();
    if (skewed || sys.hermite_face_velocity) {
      const Vec3 d = mesh.cell_centroid(N) - mesh.cell_centroid(P);
      const Real hw = -0.5 * w * (1.0 - w);
      Vec3 du = Vec3::Zero();
      for (int i = 0; i < dim; ++i) {
        const Vec3& gp_u = st.grad_u[i][P];
        const Vec3& gn_u = st.grad_u[i][N];
        if (skewed) du[i] += (w * gp_u + (1.0 - w) * gn_u).dot(skew);
        if (sys.hermite_face_velocity) du[i] += hw * (gn_u - gp_u).dot(d);
      }
      if (face_mean) du += st.face_mean_u[f];  // tets: tet_face_mean.hpp (zero elsewhere)
      const Real kappa = (sys.alpha * a_f - sys.time.beta0 * tc_f) / a_f;
      out.flux[f] += rho * kappa * du.dot(s);
    }
    if (sys.consistent) {  // SIMPLEC: p' coefficient rho V_f / (a~ - sum |a_nb|)_f |S|^2/(d.S)
      const Real ac_f = w * sys.consistent_diag(P) + (1.0 - w) * sys.consistent_diag(N);
      out.p_coeff[f] = rho * v_f / ac_f * g.coeff[f];
    }
    if (split) out.flux_without_pressure[f] = out.flux[f] - pressure_terms;
  }
  for (Index f = ni; f < nf; ++f) {
    const auto fb = static_cast<std::size_t>(f - ni);
    const Index P = mesh.owner(f);
    const Vec3& s = mesh.face_area_vector(f);
    switch (st.boundary.velocity_kind[fb]) {
      case FaceVelocityBc::dirichlet:
        out.flux[f] = rho * st.boundary.velocity[fb].dot(s);
        if (split) out.flux_without_pressure[f] = out.flux[f];
        break;
      case FaceVelocityBc::symmetry:
        out.flux[f] = 0.0;
        break;
      case FaceVelocityBc::zero_gradient: {
        const Real df = mesh.cell_volume(P) / sys.a_tilde[P];
        const bool fixed = st.boundary.pressure_fixed[fb] != 0;
        const Real pb = fixed ? st.boundary.pressure[fb] : st.p[P] + st.grad_p[P].dot(g.r_owner[f]);
        const Vec3 e = s - g.t_vec[f];
        out.d_face[f] = df;
        out.p_coeff[f] = fixed ? rho * df * g.coeff[f] : 0.0;
        if (fixed && sys.consistent) {
          out.p_coeff[f] = rho * mesh.cell_volume(P) / sys.consistent_diag(P) * g.coeff[f];
        }
        Real gp_e = grad_p[P].dot(e);
        if (own_gradient && non_orthogonal(f)) gp_e += (grad_p[P] - st.grad_p[P]).dot(g.t_vec[f]);
        out.flux[f] = rho * ustar[P].dot(s) - rho * df * g.coeff[f] * (pb - st.p[P]) +
                      rho * df * gp_e + memory(f, sys.time_coeff[P] / sys.a_tilde[P]);
        const Real pressure_terms =
            rho * u_pressure[P].dot(s) - rho * df * g.coeff[f] * (pb - st.p[P]) + rho * df * gp_e;
        // grad u . n = 0 holds the face value at the foot x_P' = x_f - delta n of the normal
        // line through x_f, not at x_P: u_f = u_P + grad u_P . (r_P - (r_P . n) n). The offset
        // is 0 on quads/hexes and O(h) on split triangles/tets, where the flux of u_P alone
        // shifts the outflow profile (an O(1) pressure error at the outlet corners). Added with
        // kappa like the face-velocity corrections above, so the converged flux carries all of it.
        {
          const Vec3 nrm = s.normalized();
          const Vec3 rt = g.r_owner[f] - g.r_owner[f].dot(nrm) * nrm;
          Vec3 du = Vec3::Zero();
          for (int i = 0; i < dim; ++i) du[i] = st.grad_u[i][P].dot(rt);
          const Real kappa =
              (sys.alpha * sys.a_tilde[P] - sys.time.beta0 * sys.time_coeff[P]) / sys.a_tilde[P];
          out.flux[f] += rho * kappa * du.dot(s);
        }
        if (split) out.flux_without_pressure[f] = out.flux[f] - pressure_terms;
        break;
      }
    }
  }
}

}  // namespace frazil::fluid
