// Plane Poiseuille flow (references.md §4): parabolic inlet, pressure outlet, no-slip walls.
// Exact: u = 6 U y (H - y)/H^2, v = 0, dp/dx = -12 mu U / H^2.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "../../unit/fluid/convergence_fit.hpp"
#include "fluid/fluid_solver.hpp"

namespace frazil::fluid {
namespace {

struct PoiseuilleResult {
  Real h, max_u_error, l2_u_error, max_v, gradient_error;
  int iterations;
};

PoiseuilleResult run_poiseuille(Index nx, Index ny, bool triangles) {
  const Real L = 2.0, H = 1.0, U = 1.0, mu = 0.1, rho = 1.0;
  const mesh::Mesh m = mesh::make_channel_2d({L, H, nx, ny, 1.0, triangles, std::nullopt});
  FluidParams prm;
  prm.density = rho;
  prm.viscosity = mu;
  prm.outer_tolerance = 1e-9;
  prm.relax_velocity = 0.8;
  prm.relax_pressure = 0.3;
  prm.max_steady_iterations = 3000;
  BoundaryConditions bcs(m);
  bcs.set("inlet", parabolic_inlet(m, "inlet", U));
  FluidSolver s(m, prm, bcs);
  const StepReport r = s.solve_steady();
  EXPECT_TRUE(r.converged) << "residual " << r.last().max_residual(2);
  PoiseuilleResult out{testing::mesh_size(m), 0, 0, 0, 0, r.outer_iterations};
  std::vector<Real> ue(static_cast<std::size_t>(m.n_cells()));
  for (Index c = 0; c < m.n_cells(); ++c) {
    ue[c] = testing::cell_average(
        m, c, [&](const Vec3& x) { return 6 * U * x.y() * (H - x.y()) / (H * H); });
    out.max_u_error = std::max(out.max_u_error, std::abs(s.velocity()[0][c] - ue[c]));
    out.max_v = std::max(out.max_v, std::abs(s.velocity()[1][c]));
  }
  out.l2_u_error = testing::l2_error(m, s.velocity()[0], ue);
  const Real g_exact = 12 * mu * U / (H * H);
  out.gradient_error = std::abs(s.pressure_drop("inlet", "outlet") / L - g_exact) / g_exact;
  return out;
}

// Order 1 (linear reconstruction): with the second-order wall gradient (issue #6,
// gradient.hpp boundary_face_gradient) the scheme is exact for the parabola at the centroids, so
// the error against exact cell averages is their O(h^2) difference (references.md §4) and the
// pressure gradient is 12 mu U / H^2 to solver tolerance (with the two-point wall flux it was
// 5.1 % and 2.0 % off, converging at order 1.34).
TEST(Poiseuille2D, Order1QuadsSmallSecondOrderError) {
  const PoiseuilleResult a = run_poiseuille(16, 8, false);
  const PoiseuilleResult b = run_poiseuille(32, 16, false);
  for (const auto& r : {a, b}) {
    std::printf("poiseuille h=%g max|du|=%.3e L2=%.3e max|v|=%.2e dp/dx rel. err=%.3e (%d it)\n",
                r.h, r.max_u_error, r.l2_u_error, r.max_v, r.gradient_error, r.iterations);
  }
  EXPECT_LT(b.l2_u_error, 0.005);  // U_mean = 1
  EXPECT_GE(std::log2(a.l2_u_error / b.l2_u_error), 1.7);
  EXPECT_GE(std::log2(a.max_u_error / b.max_u_error), 1.5);
  EXPECT_LT(a.gradient_error, 1e-6);
  EXPECT_LT(b.gradient_error, 1e-6);
}

}  // namespace
}  // namespace frazil::fluid
