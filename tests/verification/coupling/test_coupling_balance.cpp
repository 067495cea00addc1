// Conservation in the coupled step (references.md §13):
//   particle volume   sum_c alpha_c V_c = sum_p pi r_p^2 at every step (round-off);
//   particle count    injected = in domain + escaped (exact; the filter runner adds captured);
//   momentum          Newton's third law for the drag: the cumulative impulse given to the
//                     fluid equals minus the cumulative drag impulse on the particles, up to
//                     the impulse still owed (one-step lag), to round-off at every step;
//                     (the owed part relative to one step's net exchange is printed).
// Small channel with walls, no filter, particles injected at the inlet and leaving at the
// outlet; gravity on, both coupling modes.
#include <gtest/gtest.h>

#include <cmath>

#include "coupling/coupled_step.hpp"
#include "fluid/fluid_solver.hpp"
#include "mesh/mesh.hpp"
#include "particles/particle_system.hpp"

namespace frazil::coupling {
namespace {

class Balance : public ::testing::TestWithParam<CouplingMode> {};

TEST_P(Balance, VolumeCountAndMomentum) {
  const CouplingMode mode = GetParam();
  const mesh::Mesh m = mesh::make_channel_2d({0.01, 0.005, 10, 5});
  fluid::FluidParams fp;
  fp.density = 850;
  fp.viscosity = 1e-3;
  fp.time_scheme = "bdf1";
  fp.max_outer_iterations = 20;
  fp.outer_tolerance = 1e-8;
  fluid::BoundaryConditions bcs(m);
  bcs.set("inlet", fluid::PatchBc::uniform_inlet(Vec3(0.1, 0, 0)));
  fluid::FluidSolver fluid(m, fp, bcs);
  fluid.set_initial_condition([](const Vec3&) { return Vec3(0.1, 0, 0); },
                              [](const Vec3&) { return 0.0; });
  particles::ParticleSystemConfig pc;
  pc.dim = 2;
  pc.gravity = Vec3(0, -9.81, 0);
  pc.drag = mode == CouplingMode::consistent ? particles::DragLaw::schiller_naumann
                                             : particles::DragLaw::paper;
  particles::ParticleSystem ps(pc);
  using PI = particles::PlaneInteraction;
  ps.planes().push_back({Vec3(0, 0, 0), Vec3(0, 1, 0), PI::block, 0, "bottom"});
  ps.planes().push_back({Vec3(0, 0.005, 0), Vec3(0, -1, 0), PI::block, 0, "top"});
  ps.planes().push_back({Vec3(0, 0, 0), Vec3(1, 0, 0), PI::escape, 0, "inlet"});
  ps.planes().push_back({Vec3(0.01, 0, 0), Vec3(-1, 0, 0), PI::escape, 0, "outlet"});
  CouplingParams cp;
  cp.mode = mode;
  if (mode == CouplingMode::paper) {
    cp.map_2d_to_3d = false;
    cp.fluid_viscosity = MixtureViscosityModel::paper;
  }
  InjectionParams ip;
  ip.concentration_ppm = 50000;
  CoupledSystem sys(m, fluid, ps, cp, {ip});
  Real max_owed_fraction = 0;
  for (int s = 0; s < 200; ++s) {
    const CoupledStepReport r = sys.step(1e-3);
    ASSERT_NEAR(r.deposited_measure, r.particle_measure, 1e-12 * r.particle_measure + 1e-300);
    ASSERT_EQ(sys.injected(), ps.store().size() + sys.escaped());
    const ExchangeBalance& b = sys.exchange().balance();
    ASSERT_LT(b.relative_error(), 1e-12) << "step " << s;
    if (b.particle_step.norm() > 0)
      max_owed_fraction = std::max(max_owed_fraction, b.owed.norm() / b.particle_step.norm());
  }
  EXPECT_GT(sys.injected(), 50);  // ~390/s at 50 000 ppm through 5 mm: ~78 in 0.2 s
  EXPECT_GT(sys.escaped(), 10);   // particles crossed the 1 cm channel and left
  const ExchangeBalance& b = sys.exchange().balance();
  EXPECT_GT(b.particle_total.norm(), 0.0);
  std::printf("owed impulse / one step's exchange: max %.3g; total exchanged %.6g N s/m\n",
              max_owed_fraction, b.particle_total.norm());
}

INSTANTIATE_TEST_SUITE_P(Modes, Balance,
                         ::testing::Values(CouplingMode::consistent, CouplingMode::paper));

}  // namespace
}  // namespace frazil::coupling
