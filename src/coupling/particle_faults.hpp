#pragma once
// The particles a coupled step cannot go on with (issue "divergence"; architecture.md "Coupling
// and the time step"): a position or a velocity with a NaN or infinite component, or a position
// in no cell of the mesh while no escape boundary removed the particle (it went through a wall
// that did not hold it, e.g. in one step longer than the wall's reach). The coupled step looks
// for them after each particle sub-step (coupled_step_particles.cpp) and stops the run with
// RunError naming the step, the time, the particle's id, the quantity and its value, and where
// the particle is: a NaN would otherwise spread to the solid fraction and the fluid, and a lost
// particle would stop the next step with less to go on.
//
//   find_particle_fault  the first faulty particle in store order, or nothing; the location
//                        test walks from each particle's last host cell (point_locator.hpp)
//   describe             "particle 12 has a non-finite velocity (nan, 0, 0) at (...)"

#include <optional>
#include <span>
#include <string>

#include "core/types.hpp"
#include "mesh/point_locator.hpp"

namespace frazil::coupling {

struct ParticleFault {
  enum class Kind { position_not_finite, velocity_not_finite, outside_mesh };
  Kind kind = Kind::position_not_finite;
  Index id = kInvalidIndex;  // the particle's id (particle_store.hpp)
  Vec3 position = Vec3::Zero(), velocity = Vec3::Zero();
};

// x, v, id: by store position; host_by_id: the last known host cell of each id (kInvalidIndex:
// unknown), the walk's start.
std::optional<ParticleFault> find_particle_fault(std::span<const Vec3> x, std::span<const Vec3> v,
                                                 std::span<const Index> id,
                                                 std::span<const Index> host_by_id,
                                                 const mesh::PointLocator& locator);

// One line: the particle, the quantity and its value, its position (and velocity).
std::string describe(const ParticleFault& fault);

}  // namespace frazil::coupling
