#pragma once
// Per-particle input/output of the a priori step (eq. 9 of the paper; method.md §3.1, §3.4):
// the end-of-step velocity without contact forces, the drag impulse that goes with it, and
// the effective contact mass m~ (how a contact impulse P applied uniformly over the step
// changes the end-of-step velocity: dv = P/m~).

#include "core/types.hpp"

namespace frazil::particles {

struct APrioriInput {
  Vec3 v = Vec3::Zero();        // v^n, m/s
  Vec3 u = Vec3::Zero();        // fluid velocity at the particle, m/s
  Vec3 f_other = Vec3::Zero();  // gravity + buoyancy/pressure-gradient force, N
  Real k = 0;                   // drag coefficient, F_D = k (u - v), kg/s
  Real m_eff = 0;               // inertia (mass, plus added mass if on), kg
  Real dt = 0;                  // s
};

struct APrioriOutput {
  Vec3 v_hat = Vec3::Zero();         // a priori end-of-step velocity
  Vec3 drag_impulse = Vec3::Zero();  // free-flight drag impulse over the step, N s
  Real m_contact = 0;                // effective contact mass m~, kg
};

}  // namespace frazil::particles
