// FluidSolver basics: input errors are typed, uniform plug flow is reproduced exactly by
// steady SIMPLE and transient PISO (symmetry walls), monitors give the imposed flow rate, and
// the corrected face fluxes are divergence-free.
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.hpp"
#include "fluid/fluid_solver.hpp"
#include "fluid/pressure_corrector.hpp"

namespace frazil::fluid {
namespace {

mesh::Mesh channel() {
  return mesh::make_channel_2d({2.0, 1.0, 10, 5, 1.0, false, std::nullopt});
}

BoundaryConditions plug_bcs(const mesh::Mesh& m) {
  BoundaryConditions bcs(m);
  bcs.set("inlet", PatchBc::uniform_inlet(Vec3(0.5, 0, 0)));
  bcs.set("bottom", PatchBc::symmetry());
  bcs.set("top", PatchBc::symmetry());
  return bcs;
}

TEST(FluidSolver, InvalidInputsAreInputErrors) {
  const mesh::Mesh m = channel();
  FluidParams p;
  p.relax_velocity = 0.0;
  EXPECT_THROW(FluidSolver(m, p, BoundaryConditions(m)), InputError);
  p = FluidParams{};
  p.algorithm = "pimple";
  EXPECT_THROW(FluidSolver(m, p, BoundaryConditions(m)), InputError);
  p = FluidParams{};
  p.order = 4;  // degrees 1..3 only: must say so, not run another degree silently
  EXPECT_THROW(FluidSolver(m, p, BoundaryConditions(m)), InputError);
  BoundaryConditions bcs(m);
  EXPECT_THROW(bcs.set("nozzle", PatchBc::no_slip_wall()), InputError);
  EXPECT_THROW(bcs.set("inlet", PatchBc::velocity_inlet({})), InputError);
  FluidSolver s(m, FluidParams{}, bcs);
  const std::vector<Real> short_field(3, 1.0);
  EXPECT_THROW(s.set_viscosity_field(short_field), InputError);
  std::vector<Real> neg(static_cast<std::size_t>(m.n_cells()), 0.0);
  neg[2] = -1.0;
  EXPECT_THROW(s.set_porous_sink(neg, neg), InputError);
  EXPECT_THROW(s.step(-1.0), InputError);
}

// A closed channel (outlet turned into a wall) cannot take a uniform inflow: the p' system has no
// solution, so the solver must refuse the data instead of losing the difference. Balanced data
// (the same speed leaving through the outlet, or a tangential lid) is accepted.
TEST(FluidSolver, ClosedDomainWithNetInflowIsAnInputError) {
  const mesh::Mesh m = channel();
  BoundaryConditions bcs(m);
  bcs.set("inlet", PatchBc::uniform_inlet(Vec3(0.5, 0, 0)));
  bcs.set("outlet", PatchBc::no_slip_wall());
  try {
    FluidSolver s(m, FluidParams{}, bcs);
    ADD_FAILURE() << "net inflow into a closed domain accepted";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("closed"), std::string::npos) << what;
    EXPECT_NE(what.find("0.5 m^2/s"), std::string::npos) << what;  // 0.5 m/s over a 1 m inlet
  }
  bcs.set("outlet", PatchBc::uniform_inlet(Vec3(0.5, 0, 0)));  // leaves at the same speed
  EXPECT_NO_THROW(FluidSolver(m, FluidParams{}, bcs));
  BoundaryConditions lid(m);
  lid.set("inlet", PatchBc::no_slip_wall());
  lid.set("outlet", PatchBc::no_slip_wall());
  lid.set("top", PatchBc::moving_wall(Vec3(1, 0, 0)));
  EXPECT_NO_THROW(FluidSolver(m, FluidParams{}, lid));
}

TEST(FluidSolver, SteadySimpleReproducesPlugFlow) {
  const mesh::Mesh m = channel();
  FluidParams p;
  p.outer_tolerance = 1e-10;
  FluidSolver s(m, p, plug_bcs(m));
  const StepReport r = s.solve_steady();
  ASSERT_TRUE(r.converged);
  for (Index c = 0; c < m.n_cells(); ++c) {
    EXPECT_NEAR(s.velocity()[0][c], 0.5, 1e-8);
    EXPECT_NEAR(s.velocity()[1][c], 0.0, 1e-8);
    EXPECT_NEAR(s.pressure()[c], 0.0, 1e-8);
  }
  EXPECT_NEAR(s.flow_rate("outlet"), 0.5, 1e-8);   // U * H, outward
  EXPECT_NEAR(s.flow_rate("inlet"), -0.5, 1e-12);  // inward
  EXPECT_LT(
      mass_imbalance(m, std::vector<Real>(s.face_mass_flux().begin(), s.face_mass_flux().end())),
      1e-8);
}

TEST(FluidSolver, PisoReproducesPlugFlow) {
  const mesh::Mesh m = channel();
  FluidParams p;
  p.algorithm = "piso";
  p.pressure_solver.rel_tolerance = 1e-10;
  p.momentum_solver.rel_tolerance = 1e-10;
  FluidSolver s(m, p, plug_bcs(m));
  s.set_initial_condition([](const Vec3&) { return Vec3(0.5, 0, 0); },
                          [](const Vec3&) { return 0.0; });
  for (int k = 0; k < 5; ++k) s.step(0.1);
  EXPECT_NEAR(s.time(), 0.5, 1e-12);
  for (Index c = 0; c < m.n_cells(); ++c) EXPECT_NEAR(s.velocity()[0][c], 0.5, 1e-7);
}

TEST(FluidSolver, NonFiniteSourceStopsTheRunWithRunError) {
  const mesh::Mesh m = channel();
  FluidSolver s(m, FluidParams{}, plug_bcs(m));
  VectorField src(m.n_cells());
  src[0][3] = std::nan("");
  s.set_momentum_source(src, std::vector<Real>(static_cast<std::size_t>(m.n_cells()), 0.0));
  EXPECT_THROW(s.solve_steady(), RunError);
}

// A closed box at rest has zero residuals until something drives it (particles arriving, a
// source switched on): that later, finite residual is not a divergence.
TEST(FluidSolver, FlowStartingFromRestIsNotTakenForDivergence) {
  const mesh::Mesh m = channel();
  BoundaryConditions walls(m);
  for (const char* patch : {"inlet", "outlet", "bottom", "top"}) {
    walls.set(patch, PatchBc::no_slip_wall());
  }
  FluidSolver s(m, FluidParams{}, walls);
  for (int k = 0; k < 3; ++k) s.step(0.01);
  VectorField src(m.n_cells());
  for (Index c = 0; c < m.n_cells(); ++c) src[0][c] = m.cell_centroid(c).y() > 0.5 ? 1.0 : -1.0;
  s.set_momentum_source(src, std::vector<Real>(static_cast<std::size_t>(m.n_cells()), 0.0));
  for (int k = 0; k < 3; ++k) EXPECT_NO_THROW(s.step(0.01)) << "step " << k;
  Real largest = 0.0;
  for (Index c = 0; c < m.n_cells(); ++c) largest = std::max(largest, std::abs(s.velocity()[0][c]));
  EXPECT_GT(largest, 1e-3);  // the source did drive a flow
  EXPECT_TRUE(std::isfinite(largest));
}

// The boundary conditions' speed: the largest Dirichlet velocity, and sqrt(2 dp / rho) over the
// fixed pressures. Inlet 0.5 m/s, outlet p = 0; then a pressure inlet at 200 Pa (rho = 1):
// sqrt(400) = 20 m/s; walls alone at rest: 0 (nothing to compare with).
TEST(FluidSolver, BoundaryVelocityScaleIsTheFastestTheBoundariesSet) {
  const mesh::Mesh m = channel();
  EXPECT_DOUBLE_EQ(boundary_velocity_scale(evaluate_boundary(m, plug_bcs(m), 0), 1.0), 0.5);
  BoundaryConditions driven(m);
  driven.set("inlet", PatchBc::pressure_inlet(200.0));
  driven.set("outlet", PatchBc::pressure_outlet(0.0));
  driven.set("bottom", PatchBc::no_slip_wall());
  driven.set("top", PatchBc::no_slip_wall());
  EXPECT_DOUBLE_EQ(boundary_velocity_scale(evaluate_boundary(m, driven, 0), 1.0), 20.0);
  BoundaryConditions walls(m);
  for (const char* patch : {"inlet", "outlet", "bottom", "top"})
    walls.set(patch, PatchBc::no_slip_wall());
  EXPECT_EQ(boundary_velocity_scale(evaluate_boundary(m, walls, 0), 1.0), 0.0);
}

// A field far faster than anything the boundaries set stops the run though it is finite: a source
// of 1e12 m/s^2 in a channel fed at 0.5 m/s.
TEST(FluidSolver, ASpeedFarAboveTheBoundariesStopsTheRun) {
  const mesh::Mesh m = channel();
  FluidParams p;
  p.density = 1.0;
  FluidSolver s(m, p, plug_bcs(m));
  VectorField src(m.n_cells());
  for (Index c = 0; c < m.n_cells(); ++c) src[1][c] = m.cell_centroid(c).x() > 0.5 ? 1e12 : -1e12;
  s.set_momentum_source(src, std::vector<Real>(static_cast<std::size_t>(m.n_cells()), 0.0));
  try {
    s.step(0.01);
    ADD_FAILURE() << "no error";
  } catch (const RunError& e) {
    EXPECT_NE(std::string(e.what()).find(
                  "times the largest speed the boundary conditions or the initial field "
                  "set, 0.5 m/s"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace frazil::fluid
