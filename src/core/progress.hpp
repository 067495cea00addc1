#pragma once
// Run progress: a bar with elapsed time, ETA and steps/s on a terminal, plain lines every few
// seconds otherwise (CI logs stay readable).
//
//   ProgressBar progress;                          // stderr; bar if it is a terminal
//   for (step = 1; ...; ++step) {
//     ...
//     progress.update(step, time / end_time);      // fraction of the run done, in [0, 1]
//   }
//   progress.finish();
//
// The ETA assumes the remaining fraction runs at the average rate so far.

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <optional>
#include <string>

namespace frazil {

struct ProgressState {
  std::int64_t step = 0;  // steps done
  double fraction = 0.0;  // of the run done, in [0, 1]
  double elapsed = 0.0;   // wall seconds since the start
};

// "42s", "4m05s", "2h03m", "3d04h"; "--" if not finite or negative.
std::string format_duration(double seconds);

// Remaining wall seconds at the average rate so far; nothing before any progress.
std::optional<double> estimate_remaining(const ProgressState& state);

// "[############..................]  40%  step 400  1m02s elapsed  ETA 1m33s  6.45 steps/s"
std::string format_progress_bar(const ProgressState& state, int bar_width = 30);

// "progress  40%  step 400  1m02s elapsed  ETA 1m33s  6.45 steps/s" (no bar)
std::string format_progress_line(const ProgressState& state);

struct ProgressOptions {
  std::FILE* stream = stderr;
  // Draw the bar (true) or print plain lines (false); default: whether `stream` is a terminal.
  std::optional<bool> interactive;
  double plain_interval = 5.0;   // s between plain lines
  double redraw_interval = 0.1;  // s between bar redraws
};

class ProgressBar {
 public:
  using Clock = std::chrono::steady_clock;

  explicit ProgressBar(ProgressOptions options = {});
  ~ProgressBar();
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;

  void update(std::int64_t step, double fraction) { update_at(step, fraction, Clock::now()); }
  // Prints the final state and ends the bar's line. Called by the destructor if needed.
  void finish();

  // update() with an explicit clock reading (tests).
  void update_at(std::int64_t step, double fraction, Clock::time_point now);
  bool interactive() const { return interactive_; }

  // Log lines and the bar share one terminal: the console log sink (run_log.cpp) calls these
  // around each line, so a line never lands in the middle of the bar. No-ops when no bar is
  // drawn on a terminal.
  static void clear_for_log_line();
  static void redraw_after_log_line();

 private:
  void draw(const ProgressState& state);
  void draw_unlocked(const ProgressState& state);  // caller holds the terminal lock

  ProgressOptions options_;
  bool interactive_;
  Clock::time_point start_;
  Clock::time_point last_draw_;
  ProgressState last_{};
  bool drawn_ = false;
  bool finished_ = false;
};

}  // namespace frazil
