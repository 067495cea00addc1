// By-pass valve zone (valve.hpp): the jump laws of its two states, the driving pressure
// difference and flow rate of an oriented zone, and the state machine with hysteresis.
#include "fluid/valve.hpp"

#include <cmath>

#include <fmt/format.h>

#include "core/error.hpp"
#include "fluid/fluid_solver.hpp"

namespace frazil::fluid {

namespace {

constexpr Real kNominalThickness = 1.0;  // [m]: only mu t/K and C2 t enter the jump

}  // namespace

void validate(const ValveParams& p, const char* prefix) {
  if (!std::isfinite(p.cracking_pressure) || !(p.cracking_pressure > 0.0))
    throw InputError(fmt::format("{}cracking_pressure = {} is outside (0, inf) Pa", prefix,
                                 p.cracking_pressure));
  if (!std::isfinite(p.reseat_pressure) || p.reseat_pressure < 0.0 ||
      p.reseat_pressure > p.cracking_pressure)
    throw InputError(fmt::format(
        "{}reseat_pressure = {} is outside [0, cracking_pressure = {}] Pa (the valve re-seats "
        "below the pressure that opens it)",
        prefix, p.reseat_pressure, p.cracking_pressure));
  if (!std::isfinite(p.loss_coefficient) || !(p.loss_coefficient > 0.0))
    throw InputError(
        fmt::format("{}loss_coefficient = {} is outside (0, inf)", prefix, p.loss_coefficient));
}

ValveJumpLaws valve_jump_laws(const ValveParams& p, Real rho, Real mu) {
  validate(p);
  const Real dp_c = p.cracking_pressure, zeta = p.loss_coefficient;
  ValveJumpLaws laws;
  const Real u_c = std::sqrt(2.0 * dp_c / (rho * zeta));
  laws.open_resistance = kOpenDarcyFraction * dp_c / u_c;
  // u_o: the positive root of (zeta rho / 2) u^2 + R_o u - dp_c = 0, in the form without
  // cancellation.
  const Real b = 0.5 * zeta * rho;
  laws.open_speed = 2.0 * dp_c /
                    (laws.open_resistance +
                     std::sqrt(laws.open_resistance * laws.open_resistance + 4.0 * b * dp_c));
  laws.shut_resistance = dp_c / (kShutLeakFraction * laws.open_speed);
  const Real t = kNominalThickness;
  laws.open = {mu * t / laws.open_resistance, t, zeta / t};
  if (p.characteristic == ValveCharacteristic::relief && p.reseat_pressure > 0.0) {
    laws.open.preload = p.reseat_pressure;
    laws.open.preload_speed = kPreloadSpeedFraction * u_c;
  }
  laws.shut = {mu * t / laws.shut_resistance, t, 0.0};
  return laws;
}

Real upstream_pressure_difference(const FluidSolver& fluid, const OrientedZone& zone) {
  const mesh::Mesh& m = fluid.mesh();
  const ScalarField& p = fluid.pressure();
  Real sum = 0.0, area = 0.0;
  for (std::size_t k = 0; k < zone.faces.size(); ++k) {
    const Index f = zone.faces[k];
    const Real a = m.face_area(f);
    sum += a * zone.upstream_sign[k] * (p[m.owner(f)] - p[m.neighbour(f)]);
    area += a;
  }
  return area > 0.0 ? sum / area : 0.0;
}

Real upstream_flow_rate(const FluidSolver& fluid, const OrientedZone& zone) {
  const std::span<const Real> flux = fluid.face_mass_flux();
  Real q = 0.0;
  for (std::size_t k = 0; k < zone.faces.size(); ++k)
    q += zone.upstream_sign[k] * flux[zone.faces[k]];
  return q / fluid.params().density;
}

Valve::Valve(OrientedZone valve, OrientedZone sensing, const ValveParams& params, Real density,
             Real viscosity)
    : valve_(std::move(valve)), sensing_(std::move(sensing)), params_(params) {
  const std::string prefix = "zone." + valve_.name + ".";
  validate(params_, prefix.c_str());
  laws_ = valve_jump_laws(params_, density, viscosity);
  if (sensing_.name.empty()) sensing_ = valve_;
  for (const OrientedZone* z : {&valve_, &sensing_}) {
    if (z->faces.empty() || z->faces.size() != z->upstream_sign.size())
      throw InputError(fmt::format("valve '{}': zone '{}' has {} faces and {} upstream signs",
                                   valve_.name, z->name, z->faces.size(), z->upstream_sign.size()));
  }
}

PorousJumpZone Valve::porous_jump_zone() const {
  return {valve_.name, valve_.faces, jump_params()};
}

void Valve::sense_between_patches(std::string upstream, std::string downstream) {
  sensing_ = OrientedZone{fmt::format("patches {} - {}", upstream, downstream), {}, {}};
  upstream_patch_ = std::move(upstream);
  downstream_patch_ = std::move(downstream);
}

bool Valve::update(FluidSolver& fluid) {
  dp_ = upstream_patch_.empty() ? upstream_pressure_difference(fluid, sensing_)
                                : fluid.pressure_drop(upstream_patch_, downstream_patch_);
  q_ = upstream_flow_rate(fluid, valve_);
  const bool was_open = open_;
  if (!open_ && dp_ >= params_.cracking_pressure) open_ = true;
  if (open_ && was_open && dp_ < params_.reseat_pressure) open_ = false;
  if (open_ == was_open) return false;
  events_.push_back({fluid.time(), open_});
  fluid.set_porous_jump_params(valve_.name, jump_params());
  return true;
}

void Valve::restore(const History& h, FluidSolver& fluid) {
  open_ = h.open;
  dp_ = h.pressure_difference;
  q_ = h.flow_rate;
  events_ = h.events;
  fluid.set_porous_jump_params(valve_.name, jump_params());
}

}  // namespace frazil::fluid
