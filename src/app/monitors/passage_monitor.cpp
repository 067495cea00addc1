#include "app/monitors/passage_monitor.hpp"

#include <fmt/format.h>

namespace frazil::app {

PassageMonitor::PassageMonitor(std::string name, std::int64_t every_steps, std::string zone,
                               coupling::ZonePassage passage,
                               const particles::ParticleSystem& particles, int dim)
    : SeriesMonitor(std::move(name), every_steps),
      zone_(std::move(zone)),
      passage_(std::move(passage)),
      particles_(&particles),
      dim_(dim) {}

std::vector<std::string> PassageMonitor::columns() const {
  return {"passed", "returned", "passed_mass", "returned_mass"};
}

std::vector<std::string> PassageMonitor::units() const {
  const char* mass = dim_ == 2 ? "kg/m" : "kg";  // per unit depth
  return {"-", "-", mass, mass};
}

std::vector<std::vector<std::size_t>> PassageMonitor::figure_groups() const {
  return {{0, 1}, {2, 3}};
}

std::vector<double> PassageMonitor::values(const fluid::FluidSolver& /*fluid*/) {
  const coupling::ZonePassageTotals& t = passage_.totals();
  return {static_cast<double>(t.passed), static_cast<double>(t.returned), t.passed_mass,
          t.returned_mass};
}

std::string PassageMonitor::report(const fluid::FluidSolver& /*fluid*/) const {
  const coupling::ZonePassageTotals& t = passage_.totals();
  return fmt::format("passage {}: {} particles crossed {} downstream ({:.4g} {} of ice), {} back",
                     name(), t.passed, zone_, t.passed_mass, dim_ == 2 ? "kg/m" : "kg", t.returned);
}

}  // namespace frazil::app
