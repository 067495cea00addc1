#pragma once
// The monitors of a run ([monitor.<name>], monitors/monitor.hpp) with their recording period:
// each records every its every_steps steps and at the last step; a restarted run continues
// each monitor's file after the recordings it had at the checkpoint.

#include <cstdint>
#include <filesystem>
#include <memory>
#include <vector>

#include "app/monitors/monitor.hpp"
#include "fluid/fluid_solver.hpp"
#include "render/figure_options.hpp"

namespace frazil::app {

class MonitorRecorder {
 public:
  // Opens each monitor's files in results/monitors; `resumed`: each monitor's recordings at the
  // checkpoint a run continues from (null for a new run). The monitors must outlive it.
  MonitorRecorder(std::vector<std::unique_ptr<Monitor>>& monitors,
                  const std::filesystem::path& results, const std::vector<std::int64_t>* resumed);
  // Records the monitors due at `step` (every monitor when `last`).
  void record(const fluid::FluidSolver& f, long step, Real time, bool last);
  const std::vector<std::int64_t>& recordings() const { return recordings_; }
  // Logs each monitor's closing report.
  void report(const fluid::FluidSolver& f) const;
  // Draws each monitor's figures into `figures`; the number of files written.
  std::size_t draw(const std::filesystem::path& figures, const render::FigureOptions& options,
                   bool steady) const;

 private:
  std::vector<std::unique_ptr<Monitor>>& monitors_;
  std::filesystem::path directory_;
  std::vector<std::int64_t> recordings_;
};

}  // namespace frazil::app
