#include "core/progress.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <mutex>

#include <fmt/format.h>

namespace frazil {

std::string format_duration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "--";
  const auto s = static_cast<long long>(std::llround(seconds));
  if (s < 60) return fmt::format("{}s", s);
  if (s < 3600) return fmt::format("{}m{:02}s", s / 60, s % 60);
  if (s < 86400) return fmt::format("{}h{:02}m", s / 3600, (s % 3600) / 60);
  return fmt::format("{}d{:02}h", s / 86400, (s % 86400) / 3600);
}

std::optional<double> estimate_remaining(const ProgressState& state) {
  const double f = std::clamp(state.fraction, 0.0, 1.0);
  if (f <= 0.0 || state.elapsed <= 0.0) return std::nullopt;
  return state.elapsed * (1.0 - f) / f;
}

namespace {
std::string details(const ProgressState& state) {
  const double f = std::clamp(state.fraction, 0.0, 1.0);
  const auto remaining = estimate_remaining(state);
  const double rate = state.elapsed > 0 ? static_cast<double>(state.step) / state.elapsed : 0.0;
  // Three significant digits, without switching to 1.23e+05 for fast runs.
  const std::string rate_text =
      rate >= 1000 ? fmt::format("{:.0f}", rate) : fmt::format("{:.3g}", rate);
  return fmt::format("{:3.0f}%  step {}  {} elapsed  ETA {}  {} steps/s", 100.0 * f, state.step,
                     format_duration(state.elapsed), remaining ? format_duration(*remaining) : "--",
                     rate_text);
}
}  // namespace

std::string format_progress_bar(const ProgressState& state, int bar_width) {
  const double f = std::clamp(state.fraction, 0.0, 1.0);
  const int filled = static_cast<int>(std::floor(f * bar_width));
  return fmt::format("[{}{}]  {}", std::string(static_cast<std::size_t>(filled), '#'),
                     std::string(static_cast<std::size_t>(bar_width - filled), '.'),
                     details(state));
}

std::string format_progress_line(const ProgressState& state) {
  return "progress " + details(state);
}

namespace {
// The one bar drawn on a terminal now, if any; guarded by terminal_mutex with its drawing.
ProgressBar* active_bar = nullptr;
std::mutex terminal_mutex;
}  // namespace

ProgressBar::ProgressBar(ProgressOptions options)
    : options_(options),
      interactive_(options.interactive.value_or(::isatty(::fileno(options.stream)) == 1)),
      start_(Clock::now()),
      last_draw_(start_) {
  const std::lock_guard lock(terminal_mutex);
  if (interactive_) active_bar = this;
}

void ProgressBar::clear_for_log_line() {
  const std::lock_guard lock(terminal_mutex);
  if (active_bar == nullptr || !active_bar->drawn_) return;
  std::fputs("\r\x1b[K", active_bar->options_.stream);
  std::fflush(active_bar->options_.stream);
}

void ProgressBar::redraw_after_log_line() {
  const std::lock_guard lock(terminal_mutex);
  if (active_bar == nullptr || !active_bar->drawn_) return;
  active_bar->draw_unlocked(active_bar->last_);
}

ProgressBar::~ProgressBar() {
  const std::lock_guard lock(terminal_mutex);
  if (active_bar == this) active_bar = nullptr;
  if (!finished_ && drawn_ && interactive_) std::fputc('\n', options_.stream);
}

void ProgressBar::update_at(std::int64_t step, double fraction, Clock::time_point now) {
  last_ = ProgressState{step, fraction, std::chrono::duration<double>(now - start_).count()};
  const double since_draw = std::chrono::duration<double>(now - last_draw_).count();
  const double interval = interactive_ ? options_.redraw_interval : options_.plain_interval;
  if (since_draw < interval) return;
  last_draw_ = now;
  draw(last_);
}

void ProgressBar::draw(const ProgressState& state) {
  const std::lock_guard lock(terminal_mutex);
  draw_unlocked(state);
}

void ProgressBar::draw_unlocked(const ProgressState& state) {
  if (interactive_) {
    // Carriage return, the bar, then clear whatever an older, longer line left behind.
    std::fprintf(options_.stream, "\r%s\x1b[K", format_progress_bar(state).c_str());
  } else {
    std::fprintf(options_.stream, "%s\n", format_progress_line(state).c_str());
  }
  std::fflush(options_.stream);
  drawn_ = true;
}

void ProgressBar::finish() {
  if (finished_) return;
  const std::lock_guard lock(terminal_mutex);
  draw_unlocked(last_);
  if (interactive_) std::fputc('\n', options_.stream);
  std::fflush(options_.stream);
  finished_ = true;
  if (active_bar == this) active_bar = nullptr;  // later log lines need no clearing
}

}  // namespace frazil
