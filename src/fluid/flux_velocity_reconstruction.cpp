#include "fluid/flux_velocity_reconstruction.hpp"

#include <Eigen/Dense>

namespace frazil::fluid {

namespace {

// Whether the cell's face moments sum_f |S_f| n_f n_f^T r_f,k vanish to round-off, r_f the
// offset of the face centroid from the cell centroid (the plain fit is then exact for linear u).
bool faces_cancel_in_pairs(const mesh::Mesh& mesh, Index c) {
  std::array<Mat3, 3> moment{Mat3::Zero(), Mat3::Zero(), Mat3::Zero()};
  Real scale = 0.0;
  for (const Index f : mesh.cell_faces(c)) {
    const Real a = mesh.face_area(f);
    const Vec3 n = mesh.face_area_vector(f) / a;
    const Vec3 r = mesh.face_centroid(f) - mesh.cell_centroid(c);
    for (int k = 0; k < 3; ++k) moment[k] += a * r[k] * n * n.transpose();
    scale += a * r.norm();
  }
  const Real tol = 1e-10 * scale;
  for (const Mat3& mk : moment)
    if (mk.cwiseAbs().maxCoeff() > tol) return false;
  return true;
}

void reconstruct(const mesh::Mesh& mesh, Real density, std::span<const Real> flux,
                 const std::array<GradientField, 3>* grad_u, VectorField& u) {
  const int dim = mesh.dim();
  for (Index c = 0; c < mesh.n_cells(); ++c) {
    const bool linear = grad_u != nullptr && !faces_cancel_in_pairs(mesh, c);
    Mat3 m = Mat3::Zero();
    Vec3 b = Vec3::Zero();
    for (const Index f : mesh.cell_faces(c)) {
      const Vec3& s = mesh.face_area_vector(f);
      const Real a = mesh.face_area(f);
      const Vec3 n = s / a;
      m += a * n * n.transpose();
      b += n * (flux[f] / density);  // the sign of n and of F flip together
      if (linear) {
        const Vec3 r = mesh.face_centroid(f) - mesh.cell_centroid(c);
        Vec3 du = Vec3::Zero();
        for (int i = 0; i < dim; ++i) du[i] = (*grad_u)[static_cast<std::size_t>(i)][c].dot(r);
        b -= n * du.dot(s);
      }
    }
    if (dim == 2) m(2, 2) = 1.0;
    const Vec3 uc = m.ldlt().solve(b);
    for (int i = 0; i < dim; ++i) u[i][c] = uc[i];
  }
}

}  // namespace

void reconstruct_velocity_from_fluxes(const mesh::Mesh& mesh, Real density,
                                      std::span<const Real> flux, VectorField& u) {
  reconstruct(mesh, density, flux, nullptr, u);
}

void reconstruct_velocity_from_fluxes(const mesh::Mesh& mesh, Real density,
                                      std::span<const Real> flux,
                                      const std::array<GradientField, 3>& grad_u, VectorField& u) {
  reconstruct(mesh, density, flux, &grad_u, u);
}

}  // namespace frazil::fluid
