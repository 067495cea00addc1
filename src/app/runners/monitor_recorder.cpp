#include "app/runners/monitor_recorder.hpp"

#include <spdlog/spdlog.h>

namespace frazil::app {

MonitorRecorder::MonitorRecorder(std::vector<std::unique_ptr<Monitor>>& monitors,
                                 const std::filesystem::path& results,
                                 const std::vector<std::int64_t>* resumed)
    : monitors_(monitors), directory_(results / "monitors"), recordings_(monitors.size(), 0) {
  if (resumed != nullptr) recordings_ = *resumed;
  if (monitors_.empty()) return;
  std::filesystem::create_directories(directory_);
  for (std::size_t k = 0; k < monitors_.size(); ++k) {
    if (resumed != nullptr) {
      monitors_[k]->reopen(directory_, static_cast<std::size_t>(recordings_[k]));
    } else {
      monitors_[k]->open(directory_);
    }
  }
}

void MonitorRecorder::record(const fluid::FluidSolver& f, long step, Real time, bool last) {
  for (std::size_t k = 0; k < monitors_.size(); ++k) {
    if (last || step % monitors_[k]->every_steps() == 0) {
      monitors_[k]->record(f, time);
      ++recordings_[k];
    }
  }
}

void MonitorRecorder::report(const fluid::FluidSolver& f) const {
  for (const auto& m : monitors_) {
    if (std::string line = m->report(f); !line.empty()) spdlog::info("{}", line);
  }
}

std::size_t MonitorRecorder::draw(const std::filesystem::path& figures,
                                  const render::FigureOptions& options, bool steady) const {
  std::size_t n = 0;
  for (const auto& m : monitors_) n += m->draw(figures, options, steady).size();
  return n;
}

}  // namespace frazil::app
