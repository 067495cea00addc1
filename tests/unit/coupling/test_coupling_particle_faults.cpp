// The particles a coupled step cannot go on with (src/coupling/particle_faults.hpp): a NaN or
// infinite position or velocity, a position in no cell of the mesh. The search finds the first in
// store order and names its id, the quantity and the values; a particle that moved to a
// neighbouring cell, or is far from its last known host, is no fault. CoupledSystem::step stops
// with RunError naming the step, its time and the particle when one ends a step non-finite or
// outside the mesh (a channel with no boundaries for the particles: nothing holds or removes them).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "coupling/coupled_step.hpp"
#include "coupling/particle_faults.hpp"
#include "fluid/fluid_solver.hpp"
#include "mesh/mesh.hpp"
#include "mesh/point_locator.hpp"
#include "particles/particle_system.hpp"

namespace frazil::coupling {
namespace {

constexpr Real kNaN = std::numeric_limits<Real>::quiet_NaN();
constexpr Real kInf = std::numeric_limits<Real>::infinity();

// 1 cm x 5 mm, 1 mm cells.
mesh::Mesh channel() {
  return mesh::make_channel_2d({0.01, 0.005, 10, 5});
}

TEST(ParticleFaults, FindsNoneWhenEveryParticleIsFiniteAndInACell) {
  const mesh::Mesh m = channel();
  const mesh::PointLocator locator(m);
  const std::vector<Vec3> x{Vec3(0.0005, 0.0005, 0), Vec3(0.0055, 0.0025, 0),
                            Vec3(0.0095, 0.0045, 0)};
  const std::vector<Vec3> v(3, Vec3(0.1, 0, 0));
  const std::vector<Index> id{4, 7, 9};
  // Hosts: the right one, a stale one (the particle moved on), none known.
  std::vector<Index> host_by_id(10, kInvalidIndex);
  host_by_id[4] = locator.locate(x[0]);
  host_by_id[7] = locator.locate(Vec3(0.0005, 0.0045, 0));
  EXPECT_FALSE(find_particle_fault(x, v, id, host_by_id, locator).has_value());
}

TEST(ParticleFaults, NamesTheFirstFaultyParticleByIdWithItsValues) {
  const mesh::Mesh m = channel();
  const mesh::PointLocator locator(m);
  const std::vector<Index> id{3, 8, 5};
  const std::vector<Index> host_by_id(10, kInvalidIndex);
  std::vector<Vec3> x{Vec3(0.001, 0.001, 0), Vec3(0.002, 0.002, 0), Vec3(0.003, 0.003, 0)};
  std::vector<Vec3> v(3, Vec3(0.1, 0, 0));

  v[1] = Vec3(kInf, 0, 0);
  x[2] = Vec3(0.003, kNaN, 0);
  std::optional<ParticleFault> f = find_particle_fault(x, v, id, host_by_id, locator);
  ASSERT_TRUE(f.has_value());
  EXPECT_EQ(f->kind, ParticleFault::Kind::velocity_not_finite);
  EXPECT_EQ(f->id, 8);
  EXPECT_EQ(describe(*f),
            "particle 8 has a non-finite velocity (inf, 0, 0) at position (0.002, 0.002, 0)");

  v[1] = Vec3(0.1, 0, 0);
  f = find_particle_fault(x, v, id, host_by_id, locator);
  ASSERT_TRUE(f.has_value());
  EXPECT_EQ(f->kind, ParticleFault::Kind::position_not_finite);
  EXPECT_EQ(f->id, 5);
  EXPECT_EQ(describe(*f),
            "particle 5 has a non-finite position (0.003, nan, 0) (velocity (0.1, 0, 0))");

  x[2] = Vec3(0.003, 0.003, 0);
  x[0] = Vec3(0.001, 0.0062, 0);  // above the channel's top, 5 mm
  f = find_particle_fault(x, v, id, host_by_id, locator);
  ASSERT_TRUE(f.has_value());
  EXPECT_EQ(f->kind, ParticleFault::Kind::outside_mesh);
  EXPECT_EQ(f->id, 3);
  EXPECT_EQ(describe(*f),
            "particle 3 is lost outside the mesh: position (0.001, 0.0062, 0) is in no cell and "
            "no escape boundary removed it (velocity (0.1, 0, 0))");
}

// A channel with a uniform flow and one particle, no boundaries for the particles, and the given
// gravity.
class FaultyStep : public ::testing::Test {
 protected:
  FaultyStep() : mesh_(channel()), bcs_(mesh_) {}
  void build(const Vec3& gravity) {
    fluid::FluidParams fp;
    fp.density = 850;
    fp.viscosity = 1e-3;
    bcs_.set("inlet", fluid::PatchBc::uniform_inlet(Vec3(0.01, 0, 0)));
    fluid_ = std::make_unique<fluid::FluidSolver>(mesh_, fp, bcs_);
    fluid_->set_initial_condition([](const Vec3&) { return Vec3(0.01, 0, 0); },
                                  [](const Vec3&) { return 0.0; });
    particles::ParticleSystemConfig pc;
    pc.dim = 2;
    pc.gravity = gravity;
    particles_ = std::make_unique<particles::ParticleSystem>(pc);
    system_ = std::make_unique<CoupledSystem>(mesh_, *fluid_, *particles_, CouplingParams{});
    system_->add_particle(Vec3(0.005, 0.0025, 0), 150e-6, 917, 0.5);
  }
  // The message of the RunError that step() throws ("" if it does not).
  std::string failed_step() {
    try {
      system_->step(1e-3);
    } catch (const RunError& e) {
      return e.what();
    }
    return "";
  }
  mesh::Mesh mesh_;
  fluid::BoundaryConditions bcs_;
  std::unique_ptr<fluid::FluidSolver> fluid_;
  std::unique_ptr<particles::ParticleSystem> particles_;
  std::unique_ptr<CoupledSystem> system_;
};

TEST_F(FaultyStep, AParticleInAFlowWithoutForcesIsNoFault) {
  build(Vec3::Zero());
  for (int n = 0; n < 3; ++n) ASSERT_EQ(failed_step(), "") << "step " << n + 1;
  EXPECT_EQ(particles_->store().size(), 1);
}

// A NaN in the particle force (here its gravity) gives a NaN velocity and position in the first
// step's particle stage.
TEST_F(FaultyStep, ANonFiniteVelocityStopsTheStepNamingStepTimeAndParticle) {
  build(Vec3(0, kNaN, 0));
  const std::string message = failed_step();
  EXPECT_EQ(message.rfind("coupling: step 1 (t = 0.001 s): particle 0 has a non-finite ", 0), 0u)
      << message;
  EXPECT_NE(message.find("nan"), std::string::npos) << message;
}

// Gravity of 1e6 m/s^2 upwards: the particle reaches some 800 m/s within its first step and leaves
// through the top (y = 5 mm), where nothing holds it.
TEST_F(FaultyStep, AParticleThatLeavesTheMeshStopsTheStepNamingWhereItIs) {
  build(Vec3(0, 1e6, 0));
  const std::string message = failed_step();
  EXPECT_EQ(message.rfind("coupling: step 1 (t = 0.001 s): particle 0 is lost outside the mesh: "
                          "position (0.005",
                          0),
            0u)
      << message;
  const Vec3 x = particles_->store().position()[0];
  EXPECT_GT(x[1], 0.005);
  EXPECT_TRUE(std::isfinite(x[1]));
}

// A particle thrown at 3 m/s into a 0.01 m/s flow would need 40 sub-steps of the 16 allowed
// and, at 16, would move 2.5 half radii in one: the step stops naming it. (The same test runs
// before every later sub-step of a step.)
TEST_F(FaultyStep, AParticleFarFasterThanTheFluidStopsTheStepNamingIt) {
  build(Vec3::Zero());
  particles_->store().velocity()[0] = Vec3(0, 3, 0);
  const std::string message = failed_step();
  EXPECT_EQ(message.rfind("coupling: step 1 (t = 0.001 s): particle 0 at (0.005, 0.0025, 0) m "
                          "moves at 3 m/s, over 10 times the fastest fluid at any particle",
                          0),
            0u)
      << message;
  EXPECT_NE(message.find("more than half the smallest radius in a particle sub-step of 6.25e-05 s "
                         "(at most 16 per step)"),
            std::string::npos)
      << message;
}

// At 50 m/s the particle would need 667 sub-steps, over four times the 16 allowed: the step stops
// before any, naming the particle, its speed and the time step.
TEST_F(FaultyStep, NeedingFarMoreSubStepsThanAllowedStopsTheStep) {
  build(Vec3::Zero());
  particles_->store().velocity()[0] = Vec3(0, 50, 0);
  const std::string message = failed_step();
  EXPECT_EQ(message.rfind("coupling: step 1 (t = 0.001 s): particle 0 at (0.005, "
                          "0.0025, 0) m moves at 50 m/s and needs 667 particle sub-steps (at most "
                          "16;",
                          0),
            0u)
      << message;
  EXPECT_NE(message.find("time.dt is too long for this flow"), std::string::npos) << message;
}

}  // namespace
}  // namespace frazil::coupling
