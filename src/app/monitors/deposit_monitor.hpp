#pragma once
// [monitor.<name>] type deposit (schema/monitor.cpp): the deposit of a filter zone in a coupled
// run (coupling/zone_deposit.hpp), one row of monitors/<name>.csv per recording: captured,
// captured_mass, thickness_mean, thickness_max, covered_fraction, solid_fraction, fuel_fraction,
// pressure_difference, zone_force, then per size class (radius edges size_classes, none when
// empty) captured_r<lo>_<hi>um and, after them all, captured_mass_r<lo>_<hi>um
// (render/monitor_figures.hpp names them; units in docs/outputs.md; per unit depth in 2D).

#include <memory>
#include <string>
#include <vector>

#include "app/monitors/monitor.hpp"
#include "coupling/coupled_step.hpp"
#include "coupling/zone_deposit.hpp"
#include "particles/particle_system.hpp"

namespace frazil::app {

class DepositMonitor : public SeriesMonitor {
 public:
  // The particles and the coupled system must outlive the monitor.
  DepositMonitor(std::string name, std::int64_t every_steps, coupling::ZoneDeposit deposit,
                 const particles::ParticleSystem& particles, const coupling::CoupledSystem& coupled,
                 Real dt, int dim, std::vector<Real> size_classes = {});

  std::vector<std::string> columns() const override;
  std::vector<std::string> units() const override;
  std::vector<double> values(const fluid::FluidSolver& fluid) override;
  std::vector<std::vector<std::size_t>> figure_groups() const override;
  std::string report(const fluid::FluidSolver& fluid) const override;

  // The last measurement (the thickness map over the zone's faces, the particles held).
  const coupling::ZoneDepositStats& last() const { return last_; }
  const coupling::ZoneDeposit& deposit() const { return deposit_; }

 private:
  coupling::ZoneDeposit deposit_;
  const particles::ParticleSystem* particles_;
  const coupling::CoupledSystem* coupled_;
  Real dt_;
  int dim_;
  std::vector<Real> classes_;
  std::vector<Index> host_;
  coupling::ZoneDepositStats last_;
};

}  // namespace frazil::app
