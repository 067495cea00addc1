#pragma once
// Kovasznay flow (references.md §2), Re = 40 on [-0.5, 1] x [-0.5, 1.5], rho = 1, nu = 1/Re:
//   u = 1 - e^(lx) cos(2 pi y),  v = l/(2 pi) e^(lx) sin(2 pi y),  p = (1 - e^(2lx))/2,
//   l = Re/2 - sqrt(Re^2/4 + 4 pi^2).
// Exact velocity on all four sides (closed domain: pressure compared after removing means);
// errors are L2 cell errors against exact cell averages (method.md §1.12).

#include <cmath>
#include <numbers>

#include "../../unit/fluid/convergence_fit.hpp"
#include "fluid/fluid_solver.hpp"

namespace frazil::fluid::testing {

// The exact solution at Re = 40, evaluated at mesh coordinates x_m in [0, 1.5] x [0, 2]
// (x = x_m - (0.5, 0.5)).
struct KovasznayExact {
  static constexpr double kRe = 40.0;
  double lambda =
      kRe / 2.0 - std::sqrt(kRe * kRe / 4.0 + 4.0 * std::numbers::pi * std::numbers::pi);
  Vec3 u(const Vec3& xm) const {
    const double x = xm.x() - 0.5, y = xm.y() - 0.5, pi = std::numbers::pi;
    return Vec3(1.0 - std::exp(lambda * x) * std::cos(2 * pi * y),
                lambda / (2 * pi) * std::exp(lambda * x) * std::sin(2 * pi * y), 0.0);
  }
  double p(const Vec3& xm) const { return 0.5 * (1.0 - std::exp(2.0 * lambda * (xm.x() - 0.5))); }
};

struct KovasznayErrors {
  double h, u, v, p;
  int iterations;
  bool converged;
  double residual;  // last normalised continuity residual
};

// nx x (4/3 nx) quads (or each split into two triangles); `order` is FluidParams::order (the MLS
// degree of the face reconstruction).
inline KovasznayErrors run_kovasznay(Index nx, bool triangles, int order = 1) {
  const KovasznayExact solution;
  const double re = KovasznayExact::kRe;
  auto exact_u = [solution](const Vec3& x) { return solution.u(x); };
  auto exact_p = [solution](const Vec3& x) { return solution.p(x); };
  const Index ny = nx * 4 / 3;
  const mesh::Mesh m = mesh::make_channel_2d({1.5, 2.0, nx, ny, 1.0, triangles, std::nullopt});
  FluidParams prm;
  prm.order = order;
  prm.density = 1.0;
  prm.viscosity = 1.0 / re;
  prm.relax_velocity = triangles ? 0.6 : 0.8;
  prm.relax_pressure = triangles ? 0.2 : 0.3;
  prm.outer_tolerance = 1e-9;
  prm.max_steady_iterations = order == 1 ? 20000 : 3000;
  prm.momentum_solver.rel_tolerance = 1e-8;
  prm.pressure_solver.rel_tolerance = 1e-8;
  BoundaryConditions bcs(m);
  const PatchBc exact = PatchBc::velocity_inlet([=](const Vec3& x, Real) { return exact_u(x); });
  for (const char* patch : {"inlet", "outlet", "bottom", "top"}) bcs.set(patch, exact);
  FluidSolver s(m, prm, bcs);
  const StepReport r = s.solve_steady();
  std::vector<double> eu(static_cast<std::size_t>(m.n_cells())), ev(eu), ep(eu);
  for (Index c = 0; c < m.n_cells(); ++c) {
    eu[c] = cell_average(m, c, [&](const Vec3& x) { return exact_u(x).x(); });
    ev[c] = cell_average(m, c, [&](const Vec3& x) { return exact_u(x).y(); });
    ep[c] = cell_average(m, c, exact_p);
  }
  return {mesh_size(m),
          l2_error(m, s.velocity()[0], eu),
          l2_error(m, s.velocity()[1], ev),
          l2_error(m, s.pressure(), ep, true),
          r.outer_iterations,
          r.converged,
          r.iterations.back().max_residual(2)};
}

}  // namespace frazil::fluid::testing
