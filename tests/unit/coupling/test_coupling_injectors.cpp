// Several injectors in one coupled system (coupled_step.hpp): each on its own patch, fed by
// that patch's own inflow. A 2D channel 2 cm x 1 cm fed through two patches, the inlet (x = 0,
// 0.1 m/s) and the bottom (y = 0, 0.02 m/s upwards), leaving through the outlet; an injector
// of 20 000 ppm on the inlet and one of 100 000 ppm on the bottom. Each injects c_k q_k T of
// ice to within one particle, q_k = U_k W_k its own patch's flux (2D: m^2/s), and its particles
// start next to its own patch. Restoring a state with another number of injectors, or two
// injectors of the same name, is an error naming them.
#include <gtest/gtest.h>

#include <string>

#include "core/error.hpp"
#include "coupling/coupled_step.hpp"
#include "fluid/fluid_solver.hpp"
#include "mesh/mesh.hpp"
#include "particles/particle_system.hpp"

namespace frazil::coupling {
namespace {

constexpr Real kLength = 0.02, kHeight = 0.01;
constexpr Real kInletSpeed = 0.1, kBottomSpeed = 0.02;

struct TwoInlets {
  mesh::Mesh mesh = mesh::make_channel_2d({kLength, kHeight, 20, 10});
  fluid::FluidParams fp = [] {
    fluid::FluidParams f;
    f.density = 850;
    f.viscosity = 1e-3;
    f.time_scheme = "bdf1";
    f.max_outer_iterations = 20;
    f.outer_tolerance = 1e-8;
    return f;
  }();
  fluid::BoundaryConditions bcs = [this] {
    fluid::BoundaryConditions b(mesh);
    b.set("inlet", fluid::PatchBc::uniform_inlet(Vec3(kInletSpeed, 0, 0)));
    b.set("bottom", fluid::PatchBc::uniform_inlet(Vec3(0, kBottomSpeed, 0)));
    return b;
  }();
  fluid::FluidSolver fluid{mesh, fp, bcs};
  particles::ParticleSystem particles{[] {
    particles::ParticleSystemConfig c;
    c.dim = 2;
    c.gravity = Vec3::Zero();
    c.drag = particles::DragLaw::schiller_naumann;
    return c;
  }()};

  TwoInlets() {
    fluid.set_initial_condition([](const Vec3&) { return Vec3(kInletSpeed, 0, 0); },
                                [](const Vec3&) { return 0.0; });
    using PI = particles::PlaneInteraction;
    particles.planes().push_back({Vec3(0, 0, 0), Vec3(0, 1, 0), PI::escape, 0, "bottom"});
    particles.planes().push_back({Vec3(0, kHeight, 0), Vec3(0, -1, 0), PI::block, 0, "top"});
    particles.planes().push_back({Vec3(0, 0, 0), Vec3(1, 0, 0), PI::escape, 0, "inlet"});
    particles.planes().push_back({Vec3(kLength, 0, 0), Vec3(-1, 0, 0), PI::escape, 0, "outlet"});
  }
};

InjectionParams injector(const std::string& name, const std::string& patch, Real ppm) {
  InjectionParams p;
  p.name = name;
  p.patch = patch;
  p.concentration_ppm = ppm;
  return p;
}

TEST(Injectors, EachIsFedByItsOwnPatch) {
  TwoInlets c;
  const std::vector<InjectionParams> injections{injector("front", "inlet", 20000),
                                                injector("floor", "bottom", 100000)};
  CoupledSystem sys(c.mesh, c.fluid, c.particles, CouplingParams{}, injections);
  ASSERT_EQ(sys.injectors().size(), 2u);
  const Real dt = 1e-3;
  const int steps = 100;
  Index injected_by_steps = 0;
  for (int s = 0; s < steps; ++s) injected_by_steps += sys.step(dt).injected_now;
  const Real time = steps * dt;
  const Real q_inlet = kInletSpeed * kHeight, q_bottom = kBottomSpeed * kLength;  // m^2/s
  EXPECT_NEAR(sys.injectors()[0].site().inflow(c.fluid), q_inlet, 1e-12 * q_inlet);
  EXPECT_NEAR(sys.injectors()[1].site().inflow(c.fluid), q_bottom, 1e-12 * q_bottom);
  const Real want[2] = {0.02 * q_inlet * time, 0.1 * q_bottom * time};  // ice area, m^2
  Index total = 0;
  for (int k = 0; k < 2; ++k) {
    const Injector& inj = sys.injectors()[static_cast<std::size_t>(k)];
    const Real one = inj.ice_measure(inj.params().r_max);
    EXPECT_EQ(inj.deferred(), 0) << k;
    EXPECT_LE(inj.injected_ice_volume(), want[k] * (1 + 1e-9)) << k;
    EXPECT_GT(inj.injected_ice_volume(), want[k] - one) << k;
    total += inj.injected();
  }
  // The two feeds differ (2e-6 and 4e-6 m^2 of ice): a shared or summed flux would not give both.
  EXPECT_GT(sys.injectors()[1].injected(), sys.injectors()[0].injected() * 3 / 2);
  EXPECT_EQ(sys.injected(), total);
  EXPECT_EQ(injected_by_steps, total);
}

TEST(Injectors, ParticlesStartNextToTheirOwnPatch) {
  TwoInlets c;
  InjectionParams floor = injector("floor", "bottom", 0);
  floor.mass_rate = 0.5;  // kg/s per metre: some 8 particles in the first step
  CoupledSystem sys(c.mesh, c.fluid, c.particles, CouplingParams{}, {floor});
  const CoupledStepReport r = sys.step(1e-3);
  ASSERT_GT(r.injected_now, 0);
  const auto x = c.particles.store().position();
  const auto rad = c.particles.store().radius();
  for (std::size_t p = 0; p < x.size(); ++p) {
    // Placed at y in [r, r + depth], then moved by one step at under 0.2 m/s.
    EXPECT_GE(x[p].y(), rad[p] - 2e-4) << p;
    EXPECT_LE(x[p].y(), rad[p] + floor.depth + 2e-4) << p;
    EXPECT_GE(x[p].x(), rad[p] - 2e-4) << p;
  }
}

TEST(Injectors, RestoreNeedsOneStatePerInjector) {
  TwoInlets c;
  CoupledSystem sys(c.mesh, c.fluid, c.particles, CouplingParams{},
                    {injector("front", "inlet", 20000), injector("floor", "bottom", 100000)});
  sys.step(1e-3);
  CoupledSystem::CarriedState s = sys.carried_state();
  ASSERT_EQ(s.injectors.size(), 2u);
  s.injectors.pop_back();
  try {
    sys.restore(s);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("1 injector states to restore, but the case has 2"),
              std::string::npos)
        << e.what();
  }
}

TEST(Injectors, NamesMustDiffer) {
  TwoInlets c;
  EXPECT_THROW(CoupledSystem(c.mesh, c.fluid, c.particles, CouplingParams{},
                             {injector("a", "inlet", 1000), injector("a", "bottom", 1000)}),
               InputError);
  EXPECT_THROW(CoupledSystem(c.mesh, c.fluid, c.particles, CouplingParams{},
                             {injector("a", "nozzle", 1000)}),
               InputError);
}

}  // namespace
}  // namespace frazil::coupling
