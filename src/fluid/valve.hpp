#pragma once
// By-pass valve on a face zone: a path around a filter that stays shut until the pressure
// difference that drives it reaches the cracking pressure, then opens, and re-seats when the
// difference falls below the (lower) reseat pressure: hysteresis, as an aircraft fuel filter's
// by-pass valve (a relief valve: cracking pressure, reseat pressure, loss coefficient of the
// open valve; Idelchik, Handbook of Hydraulic Resistance, 4th ed., 2007, for loss coefficients).
//
// The zone is a porous jump zone of FluidSolver (porous_jump.hpp) whose law follows the state:
//   open:  J = R_o u_n + zeta rho |u_n| u_n / 2       (PorousJumpParams with C2 t = zeta)
//          (+ dp_r u_n / sqrt(u_n^2 + u_s^2) with the relief characteristic, below)
//   shut:  J = R_s u_n                                 (Darcy only)
// with the valve's own speed scale u_c = sqrt(2 dp_c / (rho zeta)), the speed through the open
// valve at the cracking pressure dp_c without the Darcy part:
//   R_o = kOpenDarcyFraction dp_c / u_c. A small Darcy part, so that the Newton linearisation
//        of the jump (porous_jump.hpp) has a non-zero slope R_o at u_n = 0, the speed through a
//        valve that has just opened. It adds kOpenDarcyFraction dp_c to the jump at u_c, and the
//        law is dp = R_o u + zeta rho u^2/2 exactly (the tests solve that quadratic).
//   R_s = dp_c / (kShutLeakFraction u_o), u_o > 0 solving R_o u + zeta rho u^2/2 = dp_c (the
//        open valve's speed at the cracking pressure): the shut valve leaks kShutLeakFraction of
//        the open valve's flow at the cracking pressure, below the 1e-6 that makes it negligible.
// The thickness of these PorousJumpParams is a nominal 1 m (only the products R = mu t/K and
// C2 t enter the jump).
//
// State machine, explicit: update() once per time step after the fluid step, as the pump inlet
// (pump_curve_inlet.hpp), so the new state applies from the next step on:
//   shut -> open  when dp >= cracking_pressure,
//   open -> shut  when dp <  reseat_pressure          (reseat <= cracking: between the two the
//                                                      valve keeps its state).
// dp, the driving pressure difference, is the area-weighted mean over the sensing zone's faces of
// p(upstream cell) - p(downstream cell): the valve's own faces, or those of another zone (the
// filter the valve by-passes). Upstream comes from a patch the flow enters through
// (zone_upstream_side.hpp), face by face. The flow rate through the valve is the volume flux
// through its faces from upstream to downstream [m^3/s; m^2/s in 2D].
//
// Usage:
//   Valve valve({"bypass", faces, signs}, {"filter", filter_faces, filter_signs}, params, rho, mu);
//   fluid.set_porous_jumps({filter_zone, valve.porous_jump_zone()});
//   loop { fluid.step(dt); if (valve.update(fluid)) log(valve.events().back()); }
//
// Verification: tests/verification/fluid/test_valve.cpp (a valve in series with a Darcy screen
// under a pressure ramp: shut leak, opening and re-seating times, open flow against the
// quadratic; a by-pass branch parallel to a filter under a rising inlet flow: opening time and
// flow split against J_filter(u_f) = J_valve(u_v)).

#include <string>
#include <vector>

#include "core/types.hpp"
#include "fluid/porous_jump.hpp"

namespace frazil::fluid {

class FluidSolver;

inline constexpr Real kOpenDarcyFraction = 1e-3;  // R_o u_c / dp_c
inline constexpr Real kShutLeakFraction = 1e-7;   // shut leak / open flow, both at dp_c

// The open valve's law. orifice: J = R_o u + zeta rho |u| u / 2, a hole that opens. relief: the
// same plus the spring's preload at the reseat pressure, J_0 = dp_r (PorousJumpParams::preload,
// smoothed over kPreloadSpeedFraction u_c): a spring-loaded relief valve holds about dp_r across
// itself while fuel flows, so an open valve whose orifice loss at the by-pass flow would be below
// dp_r does not re-seat at the next step and open again (chatter, one switch per step).
enum class ValveCharacteristic { orifice, relief };
inline constexpr Real kPreloadSpeedFraction = 1e-2;  // u_s / u_c

struct ValveParams {
  Real cracking_pressure = 0.0;  // dp_c [Pa], finite > 0
  Real reseat_pressure = 0.0;    // dp_r [Pa], finite, 0 <= dp_r <= dp_c
  Real loss_coefficient = 0.0;   // zeta [-], finite > 0
  ValveCharacteristic characteristic = ValveCharacteristic::orifice;
};

// Throws InputError naming `key_prefix` + the member and its allowed range.
void validate(const ValveParams& params, const char* key_prefix = "valve.");

// The jump laws of the two states (above) for a fluid of density rho and viscosity mu.
struct ValveJumpLaws {
  PorousJumpParams open, shut;
  Real open_resistance = 0.0;  // R_o [Pa s/m]
  Real shut_resistance = 0.0;  // R_s [Pa s/m]
  Real open_speed = 0.0;       // u_o [m/s]: the open valve's speed at the cracking pressure
};
ValveJumpLaws valve_jump_laws(const ValveParams& params, Real density, Real viscosity);

// Faces of a zone with the side each one's upstream cell is on (+1 owner, -1 neighbour).
struct OrientedZone {
  std::string name;
  std::vector<Index> faces;
  std::vector<int> upstream_sign;
};

// Area-weighted mean of p(upstream cell) - p(downstream cell) over the zone's faces [Pa].
Real upstream_pressure_difference(const FluidSolver& fluid, const OrientedZone& zone);
// Volume flux through the zone's faces from upstream to downstream [m^3/s; 2D m^2/s].
Real upstream_flow_rate(const FluidSolver& fluid, const OrientedZone& zone);

struct ValveEvent {
  Real time = 0.0;  // the time at the end of the step after which the state changed [s]
  bool opened = false;
};

class Valve {
 public:
  // valve: its zone (the porous jump zone of that name in the solver); sensing: the zone whose
  // pressure difference drives it, or an empty name to sense across the valve itself. Throws
  // InputError for bad params or a zone without faces or signs.
  Valve(OrientedZone valve, OrientedZone sensing, const ValveParams& params, Real density,
        Real viscosity);

  const std::string& name() const { return valve_.name; }
  const OrientedZone& zone() const { return valve_; }  // its faces and their upstream sides
  const ValveParams& params() const { return params_; }
  const ValveJumpLaws& laws() const { return laws_; }
  // The porous jump zone to give the solver (FluidSolver::set_porous_jumps), in the current state.
  PorousJumpZone porous_jump_zone() const;
  const PorousJumpParams& jump_params() const { return open_ ? laws_.open : laws_.shut; }
  // The zone whose pressure difference drives the valve (the valve's own when none was given),
  // or "patches A - B" (sense_between_patches).
  const std::string& sensing_zone() const { return sensing_.name; }
  // Drives the valve by the difference of the area-weighted mean pressures of two patches
  // (FluidSolver::pressure_drop) instead of a zone's: the pressures of the housing upstream and
  // downstream of the filter, as a by-pass valve's spring chamber sees them, where a deposit's
  // pressure drop lies in the cells before the filter's faces rather than across them.
  void sense_between_patches(std::string upstream, std::string downstream);

  // After a step: measures dp and the flow rate, switches the state when dp says so and gives
  // the solver the new law. True when the state changed (events().back() says how and when).
  bool update(FluidSolver& fluid);

  bool is_open() const { return open_; }
  Real pressure_difference() const { return dp_; }  // dp at the last update [Pa]
  Real flow_rate() const { return q_; }             // through the valve at the last update
  const std::vector<ValveEvent>& events() const { return events_; }

  // What update() carries from one step to the next (checkpoints).
  struct History {
    bool open = false;
    Real pressure_difference = 0.0, flow_rate = 0.0;
    std::vector<ValveEvent> events;
  };
  History history() const { return {open_, dp_, q_, events_}; }
  // Restores the state and gives the solver its law.
  void restore(const History& history, FluidSolver& fluid);

 private:
  OrientedZone valve_, sensing_;
  std::string upstream_patch_, downstream_patch_;  // sense_between_patches; empty: a zone
  ValveParams params_;
  ValveJumpLaws laws_;
  bool open_ = false;
  Real dp_ = 0.0, q_ = 0.0;
  std::vector<ValveEvent> events_;
};

}  // namespace frazil::fluid
