#pragma once
// [monitor.<name>] type passage (schema/monitor.cpp): the particles that cross a filter or valve
// zone in a coupled run (coupling/zone_passage.hpp), one row of monitors/<name>.csv per
// recording: passed, returned, passed_mass, returned_mass, totals since the start, then per size
// class of the passage (its class_edges) passed_r<lo>_<hi>um and, after them all,
// passed_mass_r<lo>_<hi>um (units in docs/outputs.md; the masses per unit depth in 2D). The runner
// calls remember() before each step and count() after it, whether or not the step is recorded.

#include <string>
#include <vector>

#include "app/monitors/monitor.hpp"
#include "coupling/zone_passage.hpp"
#include "particles/particle_system.hpp"

namespace frazil::app {

class PassageMonitor : public SeriesMonitor {
 public:
  // The particles must outlive the monitor.
  PassageMonitor(std::string name, std::int64_t every_steps, std::string zone,
                 coupling::ZonePassage passage, const particles::ParticleSystem& particles,
                 int dim);

  void remember() { passage_.remember(particles_->store()); }
  void count() { passage_.count(particles_->store()); }
  coupling::ZonePassage& passage() { return passage_; }  // checkpoints

  std::vector<std::string> columns() const override;
  std::vector<std::string> units() const override;
  std::vector<double> values(const fluid::FluidSolver& fluid) override;
  std::vector<std::vector<std::size_t>> figure_groups() const override;
  std::string report(const fluid::FluidSolver& fluid) const override;

 private:
  std::string zone_;
  coupling::ZonePassage passage_;
  const particles::ParticleSystem* particles_;
  int dim_;
};

}  // namespace frazil::app
