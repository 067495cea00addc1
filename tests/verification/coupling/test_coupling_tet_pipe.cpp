// The coupled system without particles on a tetrahedral pipe (Gmsh) against the fluid solver
// alone. The coupled system rebuilds the cell velocities from the face fluxes
// (FluidParams::cell_velocity_from_fluxes, method.md §2.3); with no particle its fluid has the
// same equations, so transient SIMPLE must converge as the fluid-only run does. Before the T_f
// part of the Rhie–Chow pressure term took the least-squares grad p (rhie_chow.hpp), the rebuilt
// gradient fed back through the non-orthogonal faces and the coupled run did not converge within
// the cap (docs/validation/coupling.md §7.4).
//
// Set-up: D = 25 mm, L = 30 mm, h = 4 mm (1340 tetrahedra); fuel rho = 850 kg/m^3,
// mu = 1e-3 Pa s; fully developed inlet of mean speed U = 0.1 m/s, zero-pressure outlet, the
// exact Hagen–Poiseuille field as initial condition; 20 BDF1 steps of 1 ms, the solver's default
// outer iterations (cap 30, tolerance 1e-6).
//
// Converges (enabled): every coupled step converges below the outer tolerance within the cap,
// and its outer iterations sum to at most 10 % more than the fluid-only run's.
// MatchesTheFluidSolver: the two velocity fields differ by less than the fluid-only run's own
// distance from Hagen–Poiseuille, and the pressure drops by less than 1 %. Without particles the
// cells are rebuilt in the balanced form (fluid/balanced_form_weight.hpp); the full-flux
// rebuild gave 3.17 Pa against 0.441 Pa (docs/validation/coupling.md §7.4).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <memory>

#include "coupling/coupled_step.hpp"
#include "fluid/fluid_solver.hpp"
#include "fluid/inlet_profiles.hpp"
#include "mesh_gmsh/generate.hpp"
#include "particles/particle_system.hpp"

namespace frazil::coupling {
namespace {

constexpr Real kRho = 850.0, kMu = 1e-3, kU = 0.1, kD = 0.025, kL = 0.03, kDt = 1e-3;
constexpr int kSteps = 20;

Vec3 poiseuille(const Vec3& x) {
  const Real r2 = (x[1] * x[1] + x[2] * x[2]) / (0.25 * kD * kD);
  return Vec3(2.0 * kU * (1.0 - r2), 0, 0);
}
// Hagen–Poiseuille: dp/dx = -32 mu U / D^2.
Real exact_pressure(const Vec3& x) {
  return 32.0 * kMu * kU / (kD * kD) * (kL - x[0]);
}

fluid::FluidParams fluid_params() {
  fluid::FluidParams fp;
  fp.density = kRho;
  fp.viscosity = kMu;
  fp.time_scheme = "bdf1";
  return fp;
}

std::unique_ptr<fluid::FluidSolver> make_fluid(const mesh::Mesh& m) {
  fluid::BoundaryConditions bcs(m);
  bcs.set("inlet", fluid::fully_developed_inlet(m, "inlet", kU));
  bcs.set("outlet", fluid::PatchBc::pressure_outlet());
  bcs.set("walls", fluid::PatchBc::no_slip_wall());
  auto f = std::make_unique<fluid::FluidSolver>(m, fluid_params(), bcs);
  f->set_initial_condition(poiseuille, exact_pressure);
  return f;
}

Real max_velocity_difference(const mesh::Mesh& m, const fluid::VectorField& a,
                             const std::function<Vec3(Index)>& b) {
  Real e = 0;
  for (Index c = 0; c < m.n_cells(); ++c) e = std::max(e, (a.at(c) - b(c)).norm());
  return e;
}

struct PipeRuns {
  int outer_alone = 0, outer_coupled = 0;
  bool all_converged = true;
  int worst_coupled = 0;  // most outer iterations of a coupled step
  Real err_alone = 0;     // max |u - u_HP| of the fluid-only run [m/s]
  Real diff = 0;          // max |u_coupled - u_fluid| [m/s]
  Real dp_alone = 0, dp_coupled = 0;
  int cap = 0;
};

PipeRuns run_both() {
  const mesh::Mesh m = mesh_gmsh::make_gmsh_pipe_3d({kD, kL, 4e-3});
  PipeRuns out;
  auto alone = make_fluid(m);
  for (int s = 0; s < kSteps; ++s) {
    const fluid::StepReport r = alone->step(kDt);
    out.all_converged = out.all_converged && r.converged;
    out.outer_alone += r.outer_iterations;
  }
  auto fluid = make_fluid(m);
  particles::ParticleSystemConfig pc;
  pc.dim = 3;
  pc.gravity = Vec3(0, -9.81, 0);
  pc.drag = particles::DragLaw::schiller_naumann;
  particles::ParticleSystem ps(pc);
  CoupledSystem sys(m, *fluid, ps, CouplingParams{});
  EXPECT_TRUE(fluid->params().cell_velocity_from_fluxes);
  out.cap = fluid->params().max_outer_iterations;
  for (int s = 0; s < kSteps; ++s) {
    const CoupledStepReport r = sys.step(kDt);
    out.all_converged = out.all_converged && r.fluid_converged;
    out.worst_coupled = std::max(out.worst_coupled, r.outer_iterations);
    out.outer_coupled += r.outer_iterations;
  }
  out.err_alone = max_velocity_difference(m, alone->velocity(),
                                          [&](Index c) { return poiseuille(m.cell_centroid(c)); });
  out.diff = max_velocity_difference(m, fluid->velocity(),
                                     [&](Index c) { return alone->velocity().at(c); });
  out.dp_alone = alone->pressure_drop("inlet", "outlet");
  out.dp_coupled = fluid->pressure_drop("inlet", "outlet");
  std::printf(
      "outer iterations over %d steps: fluid-only %d, coupled %d (most in a step %d, cap %d)\n"
      "max |u - u_HP| fluid-only %.3e m/s; max |u_coupled - u_fluid| %.3e m/s\n"
      "dp: exact %.5f Pa, fluid-only %.5f, coupled %.5f\n",
      kSteps, out.outer_alone, out.outer_coupled, out.worst_coupled, out.cap, out.err_alone,
      out.diff, exact_pressure(Vec3::Zero()), out.dp_alone, out.dp_coupled);
  return out;
}

// Both tests read one pair of runs.
const PipeRuns& runs() {
  static const PipeRuns r = run_both();
  return r;
}

TEST(CoupledTetPipe, WithoutParticlesConvergesLikeTheFluidSolver) {
  const PipeRuns& r = runs();
  EXPECT_TRUE(r.all_converged);
  EXPECT_LT(r.worst_coupled, r.cap);
  EXPECT_LE(r.outer_coupled, 1.1 * r.outer_alone);
}

TEST(CoupledTetPipe, WithoutParticlesMatchesTheFluidSolver) {
  const PipeRuns& r = runs();
  EXPECT_LT(r.diff, r.err_alone);
  EXPECT_LT(std::abs(r.dp_coupled - r.dp_alone), 0.01 * r.dp_alone);
}

}  // namespace
}  // namespace frazil::coupling
