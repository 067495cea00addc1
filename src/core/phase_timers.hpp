#pragma once
// Named phase timers: wall time per phase (mesh, fluid solve, contacts, output, ...) accumulated
// over a run, and the summary table printed at its end.
//
//   PhaseTimers timers;
//   for (...) {
//     timers.time("momentum predictor", [&] { predict(...); });
//     const Report r = timers.time("contact projection", [&] { return project(...); });
//     { auto t = timers.scope("output"); write(...); }  // a scope that is not one call
//   }
//   spdlog::info("\n{}", timers.summary_table(total_wall_seconds));
//
// Phases appear in the table in the order they were first used. Not thread-safe: time phases
// from the thread that orchestrates the step, not inside parallel loops.

#include <chrono>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace frazil {

struct PhaseTime {
  std::string name;
  double seconds = 0.0;
  long calls = 0;
};

class PhaseTimers {
 public:
  // Adds `seconds` and one call to the phase (created on first use).
  void add(std::string_view phase, double seconds);
  // Adds another timer's phase, its seconds and its calls.
  void add(const PhaseTime& total);

  // Times the enclosing scope as one call of `phase`.
  class Scope {
   public:
    Scope(PhaseTimers& timers, std::string_view phase);
    ~Scope();
    Scope(const Scope&) = delete;
    Scope& operator=(const Scope&) = delete;

   private:
    PhaseTimers& timers_;
    std::string phase_;
    std::chrono::steady_clock::time_point start_;
  };
  [[nodiscard]] Scope scope(std::string_view phase) { return Scope(*this, phase); }

  // Runs `stage()` as one call of `phase` and returns what it returns: the one way a time step
  // times its stages, so that the step reads as the list of them.
  template <class Stage>
  decltype(auto) time(std::string_view phase, Stage&& stage) {
    const Scope timed(*this, phase);
    return std::forward<Stage>(stage)();
  }

  const std::vector<PhaseTime>& phases() const { return phases_; }
  // Seconds spent in the phase so far (0 if never used).
  double seconds(std::string_view phase) const;

  // A table: phase, calls, total s, mean per call, share of `wall_seconds` (the run's elapsed
  // time; phases may overlap or leave gaps, so shares need not sum to 100 %).
  std::string summary_table(double wall_seconds) const;

 private:
  PhaseTime& phase(std::string_view name);  // found, or appended with nothing in it
  std::vector<PhaseTime> phases_;
};

}  // namespace frazil
