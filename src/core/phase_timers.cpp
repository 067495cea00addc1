#include "core/phase_timers.hpp"

#include <algorithm>

#include <fmt/format.h>

namespace frazil {

PhaseTime& PhaseTimers::phase(std::string_view name) {
  auto it = std::find_if(phases_.begin(), phases_.end(),
                         [&](const PhaseTime& p) { return p.name == name; });
  if (it == phases_.end()) it = phases_.insert(phases_.end(), PhaseTime{std::string(name)});
  return *it;
}

void PhaseTimers::add(std::string_view name, double seconds) {
  PhaseTime& p = phase(name);
  p.seconds += seconds;
  p.calls += 1;
}

void PhaseTimers::add(const PhaseTime& total) {
  PhaseTime& p = phase(total.name);
  p.seconds += total.seconds;
  p.calls += total.calls;
}

double PhaseTimers::seconds(std::string_view phase) const {
  for (const PhaseTime& p : phases_) {
    if (p.name == phase) return p.seconds;
  }
  return 0.0;
}

PhaseTimers::Scope::Scope(PhaseTimers& timers, std::string_view phase)
    : timers_(timers), phase_(phase), start_(std::chrono::steady_clock::now()) {}

PhaseTimers::Scope::~Scope() {
  const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - start_;
  timers_.add(phase_, elapsed.count());
}

namespace {
std::string per_call(double seconds) {
  if (seconds >= 1.0) return fmt::format("{:.3f} s", seconds);
  if (seconds >= 1e-3) return fmt::format("{:.3f} ms", seconds * 1e3);
  return fmt::format("{:.3f} us", seconds * 1e6);
}
}  // namespace

std::string PhaseTimers::summary_table(double wall_seconds) const {
  std::size_t width = 5;
  for (const PhaseTime& p : phases_) width = std::max(width, p.name.size());
  std::string out = fmt::format("{:<{}}  {:>8}  {:>10}  {:>12}  {:>6}\n", "phase", width, "calls",
                                "total s", "per call", "share");
  for (const PhaseTime& p : phases_) {
    const double share = wall_seconds > 0 ? 100.0 * p.seconds / wall_seconds : 0.0;
    out += fmt::format("{:<{}}  {:>8}  {:>10.3f}  {:>12}  {:>5.1f}%\n", p.name, width, p.calls,
                       p.seconds, per_call(p.calls > 0 ? p.seconds / p.calls : 0.0), share);
  }
  out += fmt::format("{:<{}}  {:>8}  {:>10.3f}\n", "wall", width, "", wall_seconds);
  return out;
}

}  // namespace frazil
