// The flux velocity reconstruction with the cell's linear variation taken out
// (fluid/flux_velocity_reconstruction.hpp): exact for a linear u on tetrahedra and split
// triangles given its gradient, where the plain fit loses O(h grad u); on rectangles, whose faces
// cancel in pairs, bit for bit the plain fit whatever gradient it is given.
#include <gtest/gtest.h>

#include <array>
#include <functional>

#include "fluid/flux_velocity_reconstruction.hpp"
#include "mesh/mesh.hpp"

namespace frazil::fluid {
namespace {

constexpr Real kRho = 850.0;
using Field = std::function<Vec3(const Vec3&)>;

// F_f = rho u(x_f) . S_f: exact for a linear u on planar faces.
std::vector<Real> fluxes_of(const mesh::Mesh& m, const Field& u) {
  std::vector<Real> f(static_cast<std::size_t>(m.n_faces()));
  for (Index k = 0; k < m.n_faces(); ++k)
    f[k] = kRho * u(m.face_centroid(k)).dot(m.face_area_vector(k));
  return f;
}

Real max_error(const mesh::Mesh& m, const VectorField& u, const Field& exact) {
  Real e = 0;
  for (Index c = 0; c < m.n_cells(); ++c)
    e = std::max(e, (u.at(c) - exact(m.cell_centroid(c))).norm());
  return e;
}

// u = u0 + A x, grad u_i = row i of A.
const Mat3 kA = (Mat3() << 3.0, -2.0, 1.5, -5.0, 1.0, 0.5, 2.0, 4.0, -4.0).finished();
Vec3 linear(const Vec3& x) {
  return Vec3(0.1, 0.02, -0.03) + kA * x;
}

std::array<GradientField, 3> gradients(const mesh::Mesh& m, const Mat3& a) {
  std::array<GradientField, 3> g;
  for (int i = 0; i < 3; ++i)
    g[static_cast<std::size_t>(i)].assign(static_cast<std::size_t>(m.n_cells()), a.row(i));
  return g;
}

TEST(FluxVelocityReconstructionLinear, LinearFieldExactOnTetrahedra) {
  const mesh::Mesh m = mesh::make_box_3d({Vec3::Zero(), Vec3::Ones(), 4, 4, 4, true});
  const std::vector<Real> flux = fluxes_of(m, linear);
  VectorField plain(m.n_cells()), fitted(m.n_cells());
  reconstruct_velocity_from_fluxes(m, kRho, flux, plain);
  reconstruct_velocity_from_fluxes(m, kRho, flux, gradients(m, kA), fitted);
  const Real h = 1.0 / 4.0;
  EXPECT_GT(max_error(m, plain, linear), 0.05 * h * kA.norm());  // the plain fit's O(h grad u)
  EXPECT_LT(max_error(m, fitted, linear), 1e-13);
}

TEST(FluxVelocityReconstructionLinear, LinearFieldExactOnSplitTriangles) {
  const mesh::Mesh m = mesh::make_channel_2d({0.1, 0.025, 12, 5, 3.0, true, std::nullopt});
  Mat3 a = kA;
  a.row(2).setZero();
  a.col(2).setZero();
  const Field u = [&](const Vec3& x) {
    return Vec3(0.1 + a(0, 0) * x[0] + a(0, 1) * x[1], 0.02 + a(1, 0) * x[0] + a(1, 1) * x[1], 0);
  };
  const std::vector<Real> flux = fluxes_of(m, u);
  VectorField plain(m.n_cells()), fitted(m.n_cells());
  reconstruct_velocity_from_fluxes(m, kRho, flux, plain);
  reconstruct_velocity_from_fluxes(m, kRho, flux, gradients(m, a), fitted);
  EXPECT_GT(max_error(m, plain, u), 1e-5);
  EXPECT_LT(max_error(m, fitted, u), 1e-14);
}

TEST(FluxVelocityReconstructionLinear, RectanglesKeepThePlainFitBitForBit) {
  const mesh::Mesh m = mesh::make_channel_2d({0.1, 0.025, 20, 8, 4.0, false, std::nullopt});
  const Field u = [](const Vec3& x) { return Vec3(0.1 + 30 * x[1] * x[1], -2 * x[0] * x[1], 0); };
  const std::vector<Real> flux = fluxes_of(m, u);
  VectorField plain(m.n_cells()), fitted(m.n_cells());
  reconstruct_velocity_from_fluxes(m, kRho, flux, plain);
  reconstruct_velocity_from_fluxes(m, kRho, flux, gradients(m, 1e3 * kA), fitted);
  for (int i = 0; i < 2; ++i)
    for (Index c = 0; c < m.n_cells(); ++c) ASSERT_EQ(fitted[i][c], plain[i][c]) << c;
}

}  // namespace
}  // namespace frazil::fluid
