// Kovasznay flow Re = 40 (references.md §2) on uniform quads with the MLS reconstruction of
// degree p = 2 and 3 (method.md §1.7-1.11: deferred correction on the first-order implicit
// operator, Gauss-point fluxes, face-integral MLS pressure gradient, Gauss-point mass fluxes):
// observed L2 orders of u, v, p against exact cell averages on 5 meshes (nx = 9 ... 36, ratio
// 4), fitted on the finest three, asserted against the method.md §1.12 table:
//   velocity  p = 2: >= 2.7,  p = 3: >= 3.7;
//   pressure  >= 2 / >= 3 (the classical Rhie–Chow term's orders), >= 2.7 / >= 3.7 with the
//             high-order term of §1.11, which rhie_chow.cpp uses for p >= 2.
// Measured (2026-12-17, high-order term, quadratic / cubic viscous Gauss-point gradients):
// p = 2 u 2.83, v 3.12, p 2.38; p = 3 u 4.42, v 4.97, p 3.41. Since then p = 2 takes cubic and
// p = 3 (2D) quartic Gauss-point gradients (fluid_solver.cpp): p = 2 u 3.67, v 3.49, p 3.62;
// p = 3 u 4.93, v 5.13, p 4.07 (2026-12-21); with the Gauss-point face velocities from the jump
// term's side values and the wall nodes (mls_flux_correction.hpp): p = 2 u 3.71, v 3.69, p 3.72;
// p = 3 u 4.87, v 5.11, p 4.08 (L2 p 2.89e-3, 8.89e-4, 1.71e-4 on nx = 18, 24, 36). See
// docs/validation/fluid.md, "MLS orders 2–3".
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>
#include <string>
#include <vector>

#include "kovasznay_run.hpp"

namespace frazil::fluid {
namespace {

struct Study {
  std::vector<double> h, u, v, p;
  double ou = 0, ov = 0, op = 0;
};

const Study& study(int order) {
  static std::map<int, Study> cache;
  auto it = cache.find(order);
  if (it != cache.end()) return it->second;
  Study s;
  std::vector<Index> nxs{9, 12, 18, 24, 36};
  for (const Index nx : nxs) {
    const testing::KovasznayErrors e = testing::run_kovasznay(nx, false, order);
    EXPECT_TRUE(e.converged) << nx;
    std::printf("kovasznay mls p=%d nx=%d h=%.4f L2 u=%.3e v=%.3e p=%.3e (%d it, residual %.1e)\n",
                order, nx, e.h, e.u, e.v, e.p, e.iterations, e.residual);
    s.h.push_back(e.h);
    s.u.push_back(e.u);
    s.v.push_back(e.v);
    s.p.push_back(e.p);
  }
  s.ou = testing::fitted_order(s.h, s.u);
  s.ov = testing::fitted_order(s.h, s.v);
  s.op = testing::fitted_order(s.h, s.p);
  std::printf("kovasznay mls p=%d orders: u %.2f v %.2f p %.2f\n", order, s.ou, s.ov, s.op);
  return cache.emplace(order, s).first->second;
}

TEST(KovasznayMls, Degree2Velocity) {
  const Study& s = study(2);
  EXPECT_GE(s.ou, 2.7);
  EXPECT_GE(s.ov, 2.7);
}

TEST(KovasznayMls, Degree2Pressure) {
  EXPECT_GE(study(2).op, 2.0);
}

TEST(KovasznayMls, Degree3Velocity) {
  const Study& s = study(3);
  EXPECT_GE(s.ou, 3.7);
  EXPECT_GE(s.ov, 3.7);
}

TEST(KovasznayMls, Degree3Pressure) {
  EXPECT_GE(study(3).op, 3.0);
}

// method.md §1.12's gate with the high-order Rhie–Chow term (rhie_chow.hpp). It failed (2.38:
// the interior pressure error converged at ~2, DISABLED_PressureErrorByRegion) until p = 2 took
// cubic Gauss-point gradients for its viscous flux (fluid_solver.cpp): the quadratic fit's
// O(h^2) viscous error went into the pressure.
TEST(KovasznayMls, Degree2PressureHighOrderRhieChow) {
  EXPECT_GE(study(2).op, 2.7);
}

// It failed with cubic Gauss-point gradients (fitted 3.41, pairwise 4.74, 2.54, 3.36, 3.45): at
// the one-sided wall and near-wall Gauss points a cubic fit's gradient is O(h^3) (no symmetric
// cancellation), an O(h^2) momentum truncation error in the wall band; pressure L2 band /
// interior on nx = 18, 24, 36: 3.53e-3, 1.29e-3, 3.09e-4 / 9.48e-4, 5.22e-4, 1.49e-4
// (DISABLED_PressureErrorByRegion). With quartic Gauss-point gradients (fluid_solver.cpp):
// fitted 4.07 (L2 p 2.85e-3, 8.83e-4, 1.70e-4 on nx = 18, 24, 36; pairwise 4.08, 4.07). Tried
// before that, each failing a gate: cubic on tie-complete stencils 3.42; plus the eta = 4/3 jump
// term p 3.76 but u 3.45 (the jump of cubic side values is O(h^3) at the walls).
TEST(KovasznayMls, Degree3PressureHighOrderRhieChow) {
  EXPECT_GE(study(3).op, 3.7);
}

// Relaxation and time-step consistency of the p >= 2 face fluxes (method.md §2.3, §1.11: the
// high-order Rhie–Chow term keeps the compact p' operator and the stored-flux memory terms): the
// same discrete steady state from steady SIMPLE with two (alpha_u, alpha_p) pairs and from BDF1
// / BDF2 time stepping with two dt, on the 9 x 12 Kovasznay mesh (exact velocity on the
// boundary, started from the exact solution). The order-1 counterparts are in
// test_cavity.cpp / test_taylor_green.cpp. Before the Gauss-point flux correction was written
// with kappa_f u (mls_flux_correction.hpp) the time-stepped states were 2.8e-2 (bdf1, dt = 1) and
// 2.1e-2 (bdf2, dt = 2) off the steady one; now 7e-10 (relaxation: 2e-9).
struct Run {
  double alpha_u = 0.8, alpha_p = 0.3;
  double dt = 0.0;  // 0: steady
  int steps = 0;
  std::string scheme = "bdf1";
};

std::vector<double> kovasznay_state(int order, const Run& r, Index nx = 9,
                                    bool report_regions = false) {
  const testing::KovasznayExact solution;
  const double re = testing::KovasznayExact::kRe;
  auto exact_u = [solution](const Vec3& x) { return solution.u(x); };
  const mesh::Mesh m = mesh::make_channel_2d({1.5, 2.0, nx, nx * 4 / 3, 1.0, false, std::nullopt});
  FluidParams prm;
  prm.order = order;
  prm.density = 1.0;
  prm.viscosity = 1.0 / re;
  prm.relax_velocity = r.alpha_u;
  prm.relax_pressure = r.alpha_p;
  prm.time_scheme = r.scheme;
  prm.outer_tolerance = 1e-11;
  prm.max_outer_iterations = 400;
  prm.max_steady_iterations = 6000;
  prm.momentum_solver.rel_tolerance = 1e-11;
  prm.pressure_solver.rel_tolerance = 1e-11;
  BoundaryConditions bcs(m);
  const PatchBc exact = PatchBc::velocity_inlet([=](const Vec3& x, Real) { return exact_u(x); });
  for (const char* patch : {"inlet", "outlet", "bottom", "top"}) bcs.set(patch, exact);
  FluidSolver s(m, prm, bcs);
  s.set_initial_condition(exact_u, [](const Vec3&) { return 0.0; });
  if (r.dt > 0.0) {
    s.set_previous_level(exact_u, r.dt);
    for (int k = 0; k < r.steps; ++k) EXPECT_TRUE(s.step(r.dt).converged) << "step " << k;
  } else {
    EXPECT_TRUE(s.solve_steady().converged);
  }
  if (report_regions) {  // pressure error in the two cell layers along the boundary vs inside
    auto exact_p = [solution](const Vec3& x) { return solution.p(x); };
    const double h = testing::mesh_size(m);
    std::vector<double> ep(static_cast<std::size_t>(m.n_cells()));
    double vol = 0.0, shift = 0.0;
    for (Index c = 0; c < m.n_cells(); ++c) {
      ep[c] = testing::cell_average(m, c, exact_p);
      shift += (s.pressure()[c] - ep[c]) * m.cell_volume(c);
      vol += m.cell_volume(c);
    }
    shift /= vol;
    double band = 0.0, inner = 0.0, emax = 0.0;
    Vec3 xmax = Vec3::Zero();
    for (Index c = 0; c < m.n_cells(); ++c) {
      const Vec3 x = m.cell_centroid(c);
      const double e = s.pressure()[c] - ep[c] - shift;
      const double dist = std::min({x.x(), 1.5 - x.x(), x.y(), 2.0 - x.y()});
      (dist < 2.0 * h ? band : inner) += e * e * m.cell_volume(c);
      if (std::abs(e) > emax) emax = std::abs(e), xmax = x;
    }
    std::printf(
        "kovasznay mls p=%d nx=%d pressure L2 band %.3e inner %.3e max %.3e at (%.3f, %.3f)\n",
        order, nx, std::sqrt(band / vol), std::sqrt(inner / vol), emax, xmax.x(), xmax.y());
  }
  std::vector<double> out(s.velocity()[0]);
  out.insert(out.end(), s.velocity()[1].begin(), s.velocity()[1].end());
  double mean = 0.0;
  for (const Real v : s.pressure()) mean += v;
  mean /= static_cast<double>(s.pressure().size());
  for (const Real v : s.pressure()) out.push_back(v - mean);
  return out;
}

double max_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double d = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) d = std::max(d, std::abs(a[k] - b[k]));
  return d;
}

TEST(KovasznayMls, Degree2SteadySolutionIndependentOfRelaxation) {
  const std::vector<double> a = kovasznay_state(2, {.alpha_u = 0.8, .alpha_p = 0.3});
  const std::vector<double> b = kovasznay_state(2, {.alpha_u = 0.6, .alpha_p = 0.5});
  const double d = max_difference(a, b);
  std::printf("kovasznay mls p=2 9x12: max |state(0.8, 0.3) - state(0.6, 0.5)| %.2e\n", d);
  EXPECT_LT(d, 1e-8);
}

TEST(KovasznayMls, Degree2SteadyStateIndependentOfDt) {
  const std::vector<double> a = kovasznay_state(2, {.alpha_u = 0.8, .alpha_p = 0.3});
  const std::vector<double> b =
      kovasznay_state(2, {.alpha_u = 0.7, .alpha_p = 0.3, .dt = 1.0, .steps = 100});
  const std::vector<double> c = kovasznay_state(
      2, {.alpha_u = 0.7, .alpha_p = 0.3, .dt = 2.0, .steps = 50, .scheme = "bdf2"});
  const double dab = max_difference(a, b), dac = max_difference(a, c);
  std::printf("kovasznay mls p=2 9x12: max |steady - bdf1 dt 1| %.2e, |steady - bdf2 dt 2| %.2e\n",
              dab, dac);
  EXPECT_LT(dab, 1e-8);
  EXPECT_LT(dac, 1e-8);
}

// Diagnostic (prints only): where the p >= 2 pressure error sits, boundary band (two cell layers)
// against the interior, on nx = 18, 24, 36. p = 3 with quartic Gauss-point gradients (2026-12-21):
// band 2.62e-3, 7.04e-4, 1.10e-4 (pairwise 4.56, 4.59), interior 1.14e-3, 5.33e-4, 1.30e-4
// (2.63, 3.49); with cubic ones the band was 3.53e-3, 1.29e-3, 3.09e-4 (3.50, 3.52).
TEST(KovasznayMls, DISABLED_PressureErrorByRegion) {
  for (const int order : {2, 3}) {
    for (const Index nx : {18, 24, 36}) {
      kovasznay_state(order, {.alpha_u = 0.8, .alpha_p = 0.3}, nx, true);
    }
  }
}

}  // namespace
}  // namespace frazil::fluid
