#include "app/monitors/passage_monitor.hpp"

#include <fmt/format.h>

#include "app/monitors/size_class_columns.hpp"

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
  std::vector<std::string> c{"passed", "returned", "passed_mass", "returned_mass"};
  append_size_class_columns(c, "passed", "passed_mass", passage_.class_edges());
  return c;
}

std::vector<std::string> PassageMonitor::units() const {
  const char* mass = dim_ == 2 ? "kg/m" : "kg";  // per unit depth
  std::vector<std::string> u{"-", "-", mass, mass};
  append_size_class_units(u, n_size_classes(passage_.class_edges()), mass);
  return u;
}

std::vector<std::vector<std::size_t>> PassageMonitor::figure_groups() const {
  std::vector<std::vector<std::size_t>> g{{0, 1}, {2, 3}};
  append_size_class_groups(g, 4, n_size_classes(passage_.class_edges()));
  return g;
}

std::vector<double> PassageMonitor::values(const fluid::FluidSolver& /*fluid*/) {
  const coupling::ZonePassageTotals& t = passage_.totals();
  std::vector<double> v{static_cast<double>(t.passed), static_cast<double>(t.returned),
                        t.passed_mass, t.returned_mass};
  for (const std::int64_t n : t.passed_by_class) v.push_back(static_cast<double>(n));
  for (const Real m : t.passed_mass_by_class) v.push_back(m);
  return v;
}

std::string PassageMonitor::report(const fluid::FluidSolver& /*fluid*/) const {
  const coupling::ZonePassageTotals& t = passage_.totals();
  return fmt::format("passage {}: {} particles crossed {} downstream ({:.4g} {} of ice), {} back",
                     name(), t.passed, zone_, t.passed_mass, dim_ == 2 ? "kg/m" : "kg", t.returned);
}

}  // namespace frazil::app
