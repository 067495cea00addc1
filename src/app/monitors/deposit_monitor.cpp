#include "app/monitors/deposit_monitor.hpp"

#include <fmt/format.h>

#include "app/monitors/size_class_columns.hpp"

namespace frazil::app {

DepositMonitor::DepositMonitor(std::string name, std::int64_t every_steps,
                               coupling::ZoneDeposit deposit,
                               const particles::ParticleSystem& particles,
                               const coupling::CoupledSystem& coupled, Real dt, int dim,
                               std::vector<Real> size_classes)
    : SeriesMonitor(std::move(name), every_steps),
      deposit_(std::move(deposit)),
      particles_(&particles),
      coupled_(&coupled),
      dt_(dt),
      dim_(dim),
      classes_(std::move(size_classes)) {}

std::vector<std::string> DepositMonitor::columns() const {
  std::vector<std::string> c{"captured",      "captured_mass",       "thickness_mean",
                             "thickness_max", "covered_fraction",    "solid_fraction",
                             "fuel_fraction", "pressure_difference", "zone_force"};
  append_size_class_columns(c, "captured", "captured_mass", classes_);
  return c;
}

std::vector<std::string> DepositMonitor::units() const {
  const bool plane = dim_ == 2;  // per unit depth
  std::vector<std::string> u{"-",  plane ? "kg/m" : "kg", "m", "m", "-", "-", "-",
                             "Pa", plane ? "N/m" : "N"};
  append_size_class_units(u, n_size_classes(classes_), plane ? "kg/m" : "kg");
  return u;
}

std::vector<std::vector<std::size_t>> DepositMonitor::figure_groups() const {
  std::vector<std::vector<std::size_t>> g{{0}, {1}, {2, 3}, {4, 5, 6}, {7}, {8}};
  append_size_class_groups(g, 9, n_size_classes(classes_));
  return g;
}

std::vector<double> DepositMonitor::values(const fluid::FluidSolver& fluid) {
  coupled_->particle_ids().gather(coupled_->host_by_id(), host_);
  last_ =
      deposit_.measure(particles_->store(), coupled_->particle_ids(), particles_->contact_network(),
                       host_, coupled_->solid_fraction().alpha_raw(), fluid.pressure(), dt_);
  const coupling::ZoneDepositStats& s = last_;
  std::vector<double> v{static_cast<double>(s.captured),
                        s.captured_mass,
                        s.thickness_mean,
                        s.thickness_max,
                        s.covered_fraction,
                        s.solid_fraction,
                        s.fuel_fraction,
                        s.pressure_difference,
                        s.zone_force};
  const std::size_t n = classes_.empty() ? 0 : classes_.size() - 1;
  for (std::size_t k = 0; k < n; ++k)
    v.push_back(k < s.radius_bin_counts.size() ? static_cast<double>(s.radius_bin_counts[k]) : 0.0);
  for (std::size_t k = 0; k < n; ++k)
    v.push_back(k < s.radius_bin_mass.size() ? s.radius_bin_mass[k] : 0.0);
  return v;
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
