// Progress reporting: durations, ETA, and what a terminal and a log each get.
#include <chrono>
#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "core/progress.hpp"

namespace frazil {
namespace {

TEST(Progress, DurationsAreCompact) {
  EXPECT_EQ(format_duration(0.0), "0s");
  EXPECT_EQ(format_duration(59.4), "59s");
  EXPECT_EQ(format_duration(59.6), "1m00s");
  EXPECT_EQ(format_duration(245.0), "4m05s");
  EXPECT_EQ(format_duration(2 * 3600 + 3 * 60 + 10), "2h03m");
  EXPECT_EQ(format_duration(3 * 86400 + 4 * 3600), "3d04h");
  EXPECT_EQ(format_duration(-1.0), "--");
  EXPECT_EQ(format_duration(1.0 / 0.0), "--");
}

TEST(Progress, EtaExtrapolatesTheAverageRate) {
  // 40 % done in 60 s: the remaining 60 % takes 90 s at the same rate.
  EXPECT_DOUBLE_EQ(*estimate_remaining({400, 0.4, 60.0}), 90.0);
  EXPECT_DOUBLE_EQ(*estimate_remaining({1000, 1.0, 60.0}), 0.0);
  EXPECT_FALSE(estimate_remaining({0, 0.0, 5.0}).has_value());
  EXPECT_FALSE(estimate_remaining({1, 0.1, 0.0}).has_value());
}

TEST(Progress, BarShowsFractionStepsElapsedEtaAndRate) {
  const ProgressState state{400, 0.4, 62.0};  // ETA 93 s, 6.45 steps/s
  EXPECT_EQ(format_progress_bar(state, 10),
            "[####......]   40%  step 400  1m02s elapsed  ETA 1m33s  6.45 steps/s");
  EXPECT_EQ(format_progress_line(state),
            "progress  40%  step 400  1m02s elapsed  ETA 1m33s  6.45 steps/s");
  EXPECT_EQ(format_progress_bar({0, 0.0, 0.0}, 4),
            "[....]    0%  step 0  0s elapsed  ETA --  0 steps/s");
  EXPECT_EQ(format_progress_bar({10, 1.7, 2.0}, 4).substr(0, 12), "[####]  100%");  // clamped
  EXPECT_EQ(format_progress_line({123456, 0.5, 2.0}),
            "progress  50%  step 123456  2s elapsed  ETA 2s  61728 steps/s");
}

// Reads everything a ProgressBar wrote to a temporary FILE*.
std::string contents(std::FILE* file) {
  std::fflush(file);
  std::rewind(file);
  std::string text;
  for (int c; (c = std::fgetc(file)) != EOF;) text += static_cast<char>(c);
  return text;
}

TEST(Progress, PlainModePrintsALineEveryInterval) {
  std::FILE* file = std::tmpfile();
  ASSERT_NE(file, nullptr);
  {
    ProgressBar bar(ProgressOptions{file, false, 5.0, 0.1});
    const auto t0 = ProgressBar::Clock::now();
    for (int step = 1; step <= 120; ++step) {  // 12 s at 0.1 s per step
      bar.update_at(step, step / 120.0, t0 + std::chrono::milliseconds(100 * step));
    }
    bar.finish();
  }
  const std::string text = contents(file);
  std::fclose(file);
  // Lines at 5 s and 10 s, then the final one; no carriage returns or escape codes.
  std::size_t lines = 0;
  for (const char c : text) lines += c == '\n';
  EXPECT_EQ(lines, 3u) << text;
  EXPECT_EQ(text.find('\r'), std::string::npos);
  EXPECT_EQ(text.find("\x1b"), std::string::npos);
  EXPECT_NE(text.find("progress  42%  step 50  5s elapsed  ETA 7s  10 steps/s\n"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("progress 100%  step 120  12s elapsed  ETA 0s  10 steps/s\n"),
            std::string::npos)
      << text;
}

TEST(Progress, TerminalModeRedrawsOneLine) {
  std::FILE* file = std::tmpfile();
  ASSERT_NE(file, nullptr);
  {
    ProgressBar bar(ProgressOptions{file, true, 5.0, 0.1});
    const auto t0 = ProgressBar::Clock::now();
    for (int step = 1; step <= 10; ++step) {
      bar.update_at(step, step / 10.0, t0 + std::chrono::milliseconds(200 * step));
    }
    bar.finish();
  }
  const std::string text = contents(file);
  std::fclose(file);
  EXPECT_EQ(text.back(), '\n');
  EXPECT_EQ(text.find('\n'), text.size() - 1) << "only the final newline";
  EXPECT_GE(std::count(text.begin(), text.end(), '\r'), 10);
}

TEST(Progress, LogLinesClearTheBarAndTheBarComesBackBelowThem) {
  std::FILE* file = std::tmpfile();
  ASSERT_NE(file, nullptr);
  const auto t0 = ProgressBar::Clock::now();
  {
    ProgressBar bar(ProgressOptions{file, true, 5.0, 0.1});
    ProgressBar::clear_for_log_line();  // nothing drawn yet: nothing to clear
    EXPECT_EQ(contents(file), "");
    bar.update_at(5, 0.5, t0 + std::chrono::seconds(1));
    const std::size_t drawn = contents(file).size();
    ProgressBar::clear_for_log_line();
    EXPECT_EQ(contents(file).substr(drawn), "\r\x1b[K");
    ProgressBar::redraw_after_log_line();
    const std::string redrawn = contents(file).substr(drawn + 4);
    EXPECT_EQ(redrawn.rfind("\r[", 0), 0u) << redrawn;
    EXPECT_NE(redrawn.find(" 50%  step 5"), std::string::npos) << redrawn;
    bar.finish();
    const std::size_t finished = contents(file).size();
    ProgressBar::clear_for_log_line();  // the bar's line is closed: later lines need nothing
    ProgressBar::redraw_after_log_line();
    EXPECT_EQ(contents(file).size(), finished);
  }
  std::fclose(file);
}

}  // namespace
}  // namespace frazil
