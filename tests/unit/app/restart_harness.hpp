#pragma once
// What the restart tests of both solvers share: the comparison of a restarted run's results
// with an uninterrupted run's (every file but the log, the resolved case and the intermediate
// checkpoints, byte for byte, and the final checkpoint), line counts, and a real `frazil`
// process started in the background (to be stopped with a signal).

#include <gtest/gtest.h>
#include <sys/types.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "cli_harness.hpp"
#include "io/checkpoint_folder.hpp"

namespace frazil::app::testing {

inline std::size_t lines_of(const std::filesystem::path& file) {
  const std::string text = slurp(file);
  return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}

// Every file of the results that a restart must reproduce, by path relative to `results`.
inline std::vector<std::filesystem::path> compared_files(const std::filesystem::path& results) {
  namespace fs = std::filesystem;
  std::vector<fs::path> files;
  for (const auto& e : fs::recursive_directory_iterator(results)) {
    const fs::path rel = fs::relative(e.path(), results);
    if (!e.is_regular_file() || rel == "log.txt" || rel == "case.toml") continue;
    if (rel.parent_path() == "checkpoints") continue;  // compared at the end step only
    files.push_back(rel);
  }
  std::sort(files.begin(), files.end());
  return files;
}

// The same files with the same bytes in `a` and `b` (at least `min_files` of them), and the
// same checkpoint at `last_step`.
inline void expect_same_results(const std::filesystem::path& a, const std::filesystem::path& b,
                                long last_step, std::size_t min_files) {
  const std::vector<std::filesystem::path> files = compared_files(a);
  EXPECT_EQ(files, compared_files(b));
  EXPECT_GE(files.size(), min_files);
  for (const auto& f : files) EXPECT_TRUE(slurp(a / f) == slurp(b / f)) << f << " differs";
  const std::string ca = slurp(io::checkpoint_path(a, last_step));
  EXPECT_FALSE(ca.empty());
  EXPECT_TRUE(ca == slurp(io::checkpoint_path(b, last_step))) << "final checkpoints differ";
}

// Starts the built `frazil` with `args`, its stdout and stderr into files, in the folder `cwd`
// (empty: this process's); returns the pid.
inline pid_t spawn(const std::vector<std::string>& args, const std::filesystem::path& out,
                   const std::filesystem::path& err, const std::filesystem::path& cwd = {}) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    std::vector<char*> argv;
    std::string exe = FRAZIL_EXECUTABLE;
    argv.push_back(exe.data());
    std::vector<std::string> copy = args;
    for (std::string& a : copy) argv.push_back(a.data());
    argv.push_back(nullptr);
    if ((!cwd.empty() && ::chdir(cwd.c_str()) != 0) || !std::freopen(out.c_str(), "w", stdout) ||
        !std::freopen(err.c_str(), "w", stderr)) {
      ::_exit(127);
    }
    ::execv(exe.c_str(), argv.data());
    ::_exit(127);
  }
  return pid;
}

}  // namespace frazil::app::testing
