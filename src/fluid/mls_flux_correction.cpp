#include "fluid/mls_flux_correction.hpp"

#include <array>

#include "core/error.hpp"

namespace frazil::fluid {

std::vector<Vec3> boundary_gauss_velocity(const mesh::Mesh& mesh, const mesh::FaceQuadrature& quad,
                                          const BoundaryFaceData& boundary,
                                          const BoundaryConditions* bcs, Real t) {
  const Index ni = mesh.n_internal_faces();
  std::vector<Vec3> ub(quad.points.size(), Vec3::Zero());
  for (Index f = ni; f < mesh.n_faces(); ++f) {
    const auto fb = static_cast<std::size_t>(f - ni);
    const Vec3& uc = boundary.velocity[fb];
    const PatchBc* bc = bcs != nullptr ? &bcs->of_patch(mesh.patch_of_face(f)) : nullptr;
    bool profile =
        bc != nullptr && bc->velocity && boundary.velocity_kind[fb] == FaceVelocityBc::dirichlet;
    if (profile) {
      const Vec3 at_centroid = bc->velocity(mesh.face_centroid(f), t);
      profile = (at_centroid - uc).norm() <= 1e-12 * (1.0 + uc.norm());
    }
    for (Index q = quad.offset[f]; q < quad.offset[f + 1]; ++q) {
      ub[q] = profile ? bc->velocity(quad.points[q], t) : uc;
    }
  }
  return ub;
}

MlsFluxCorrection::MlsFluxCorrection(const mesh::Mesh& mesh,
                                     const MlsReconstructionOptions& options,
                                     const std::vector<unsigned char>& dirichlet)
    : rec_(std::make_shared<const MlsFaceReconstruction>(
          mesh, options,
          dirichlet.empty()
              ? std::vector<unsigned char>(static_cast<std::size_t>(mesh.n_boundary_faces()), 0)
              : dirichlet)) {}

MlsFluxCorrection::MlsFluxCorrection(std::shared_ptr<const MlsFaceReconstruction> reconstruction)
    : rec_(std::move(reconstruction)) {
  if (!rec_) throw InputError("fluid MLS flux correction: null reconstruction");
}

void MlsFluxCorrection::apply(const mesh::Mesh& mesh, const FvGeometry& geom, Real density,
                              const MomentumSystem& sys, const VectorField& u,
                              const BoundaryFaceData& boundary, const BoundaryConditions* bcs,
                              Real t, std::vector<Real>& flux) const {
  correct(mesh, geom, density, &sys, u, boundary, bcs, t, flux);
}

void MlsFluxCorrection::apply(const mesh::Mesh& mesh, const FvGeometry& geom, Real density,
                              const VectorField& u, const BoundaryFaceData& boundary,
                              const BoundaryConditions* bcs, Real t,
                              std::vector<Real>& flux) const {
  correct(mesh, geom, density, nullptr, u, boundary, bcs, t, flux);
}

void MlsFluxCorrection::correct(const mesh::Mesh& mesh, const FvGeometry& geom, Real density,
                                const MomentumSystem* sys, const VectorField& u,
                                const BoundaryFaceData& boundary, const BoundaryConditions* bcs,
                                Real t, std::vector<Real>& flux) const {
  const MlsFaceReconstruction& rec = *rec_;
  const Index ni = mesh.n_internal_faces();
  const int dim = mesh.dim();
  const auto& qd = rec.quadrature();
  const std::vector<Vec3> ub = boundary_gauss_velocity(mesh, qd, boundary, bcs, t);
  const Index nc = mesh.n_cells();
  std::array<MlsField, 3> field;
  for (int i = 0; i < dim; ++i) {
    auto& v = field[i].values;
    v.assign(u[i].begin(), u[i].end());
    v.resize(static_cast<std::size_t>(rec.n_columns()));
    for (Index e = 0; e < rec.n_extra(); ++e) v[nc + e] = ub[rec.extra_gauss(e)][i];
  }
  rec.prepare(std::span(field.data(), static_cast<std::size_t>(dim)));
  for (Index f = 0; f < ni; ++f) {
    const Index P = mesh.owner(f), N = mesh.neighbour(f);
    const Real w = geom.weight[f];
    const Vec3& s = mesh.face_area_vector(f);
    Real d = 0.0;
    for (int i = 0; i < dim; ++i) {
      Real uq = 0.0;
      for (Index q = qd.offset[f]; q < qd.offset[f + 1]; ++q) {
        uq += qd.weights[q] * 0.5 *
              (rec.high_value_left(q, field[i]) + rec.high_value_right(q, field[i]));
      }
      d += (uq - (w * u[i][P] + (1.0 - w) * u[i][N])) * s[i];
    }
    // kappa_f = (alpha a~_f - beta0 (rho V/dt)_f) / a~_f, interpolated as in rhie_chow.cpp.
    Real kappa = 1.0;
    if (sys != nullptr) {
      const Real a_f = w * sys->a_tilde[P] + (1.0 - w) * sys->a_tilde[N];
      const Real tc_f = w * sys->time_coeff[P] + (1.0 - w) * sys->time_coeff[N];
      kappa = (sys->alpha * a_f - sys->time.beta0 * tc_f) / a_f;
    }
    flux[f] += density * kappa * d;
  }
  for (Index f = ni; f < mesh.n_faces(); ++f) {
    const auto fb = static_cast<std::size_t>(f - ni);
    if (boundary.velocity_kind[fb] != FaceVelocityBc::dirichlet) continue;
    Vec3 mean = Vec3::Zero();
    for (Index q = qd.offset[f]; q < qd.offset[f + 1]; ++q) mean += qd.weights[q] * ub[q];
    flux[f] += density * (mean - boundary.velocity[fb]).dot(mesh.face_area_vector(f));
  }
}

}  // namespace frazil::fluid
