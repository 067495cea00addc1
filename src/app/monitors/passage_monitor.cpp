#include "app/monitors/passage_monitor.hpp"

#include <fmt/format.h>

#include "render/monitor_figures.hpp"

namespace frazil::app {

PassageMonitor::PassageMonitor(std::string name, std::int64_t every_steps, std::string zone,
                               coupling::ZonePassage passage,
                               const particles::ParticleSystem& particles, int dim)
    : SeriesMonitor(std::move(name), every_steps),
      zone_(std::move(zone)),
      passage_(std::move(passage)),
      particles_(&particles),
      dim_(dim) {}

namespace {
std::size_t n_classes(const coupling::ZonePassage& p) {
  return p.class_edges().empty() ? 0 : p.class_edges().size() - 1;
}
}  // namespace

std::vector<std::string> PassageMonitor::columns() const {
  std::vector<std::string> c{"passed", "returned", "passed_mass", "returned_mass"};
  const std::vector<Real>& e = passage_.class_edges();
  for (const char* prefix : {"passed", "passed_mass"})
    for (std::size_t k = 0; k < n_classes(passage_); ++k)
      c.push_back(render::size_class_column(prefix, e[k], e[k + 1]));
  return c;
}

std::vector<std::string> PassageMonitor::units() const {
  const char* mass = dim_ == 2 ? "kg/m" : "kg";  // per unit depth
  std::vector<std::string> u{"-", "-", mass, mass};
  u.insert(u.end(), n_classes(passage_), "-");
  u.insert(u.end(), n_classes(passage_), mass);
  return u;
}

std::vector<std::vector<std::size_t>> PassageMonitor::figure_groups() const {
  std::vector<std::vector<std::size_t>> g{{0, 1}, {2, 3}};
  const std::size_t n = n_classes(passage_);
  if (n == 0) return g;
  std::vector<std::size_t> counts, masses;
  for (std::size_t k = 0; k < n; ++k) {
    counts.push_back(4 + k);
    masses.push_back(4 + n + k);
  }
  g.push_back(counts);
  g.push_back(masses);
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
