#include "app/monitors/deposit_monitor.hpp"

#include <fmt/format.h>

namespace frazil::app {

DepositMonitor::DepositMonitor(std::string name, std::int64_t every_steps,
                               coupling::ZoneDeposit deposit,
                               const particles::ParticleSystem& particles,
                               const coupling::CoupledSystem& coupled, Real dt, int dim)
    : SeriesMonitor(std::move(name), every_steps),
      deposit_(std::move(deposit)),
      particles_(&particles),
      coupled_(&coupled),
      dt_(dt),
      dim_(dim) {}

std::vector<std::string> DepositMonitor::columns() const {
  return {"captured",      "captured_mass",       "thickness_mean",
          "thickness_max", "covered_fraction",    "solid_fraction",
          "fuel_fraction", "pressure_difference", "zone_force"};
}

std::vector<std::string> DepositMonitor::units() const {
  const bool plane = dim_ == 2;  // per unit depth
  return {"-", plane ? "kg/m" : "kg", "m", "m", "-", "-", "-", "Pa", plane ? "N/m" : "N"};
}

std::vector<std::vector<std::size_t>> DepositMonitor::figure_groups() const {
  return {{0}, {1}, {2, 3}, {4, 5, 6}, {7}, {8}};
}

std::vector<double> DepositMonitor::values(const fluid::FluidSolver& fluid) {
  coupled_->particle_ids().gather(coupled_->host_by_id(), host_);
  last_ =
      deposit_.measure(particles_->store(), coupled_->particle_ids(), particles_->contact_network(),
                       host_, coupled_->solid_fraction().alpha_raw(), fluid.pressure(), dt_);
  const coupling::ZoneDepositStats& s = last_;
  return {static_cast<double>(s.captured),
          s.captured_mass,
          s.thickness_mean,
          s.thickness_max,
          s.covered_fraction,
          s.solid_fraction,
          s.fuel_fraction,
          s.pressure_difference,
          s.zone_force};
}

std::string DepositMonitor::report(const fluid::FluidSolver& /*fluid*/) const {
  const coupling::ZoneDepositStats& s = last_;
  return fmt::format(
      "deposit {}: {} particles held ({:.4g} {}), thickness mean {:.3g} mm, max {:.3g} mm, "
      "{:.3g} % of the zone covered, fuel fraction {:.3f}, pressure difference {:.4g} Pa",
      name(), s.captured, s.captured_mass, dim_ == 2 ? "kg/m" : "kg", 1e3 * s.thickness_mean,
      1e3 * s.thickness_max, 100 * s.covered_fraction, s.fuel_fraction, s.pressure_difference);
}

}  // namespace frazil::app
