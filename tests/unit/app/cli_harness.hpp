#pragma once
// Runs `frazil` for the CLI tests: in-process through run_cli() (with a chosen runner
// registry) or as the built executable through the shell, capturing exit code and output.

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "app/cli.hpp"

namespace frazil::app::testing {

struct CliResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};

inline CliResult run_in_process(std::vector<std::string> args, const RunnerRegistry& runners) {
  args.insert(args.begin(), "frazil");
  std::vector<const char*> argv;
  for (const std::string& a : args) argv.push_back(a.c_str());
  std::ostringstream out, err;
  CliResult result;
  result.exit_code = run_cli(static_cast<int>(argv.size()), argv.data(), runners, out, err);
  result.out = out.str();
  result.err = err.str();
  return result;
}

inline std::string shell_quote(const std::string& arg) {
  std::string quoted = "'";
  for (const char c : arg) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

inline std::string slurp(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// Runs the real executable (FRAZIL_EXECUTABLE) with `args`.
inline CliResult run_executable(const std::vector<std::string>& args) {
  const auto dir = std::filesystem::temp_directory_path();
  const std::string tag = std::to_string(::getpid());
  const auto out_file = dir / ("frazil_cli_out_" + tag);
  const auto err_file = dir / ("frazil_cli_err_" + tag);
  std::string command = shell_quote(FRAZIL_EXECUTABLE);
  // Appended piece by piece: GCC 12 reports a false -Wrestrict for `" " + std::string&&` here.
  for (const std::string& a : args) {
    command += ' ';
    command += shell_quote(a);
  }
  command += " >";
  command += shell_quote(out_file.string());
  command += " 2>";
  command += shell_quote(err_file.string());
  const int status = std::system(command.c_str());
  CliResult result;
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  result.out = slurp(out_file);
  result.err = slurp(err_file);
  std::filesystem::remove(out_file);
  std::filesystem::remove(err_file);
  return result;
}

// `frazil run` arguments for the filter case shrunk to 2 cm x 1 cm, 20 x 10 cells, `steps` steps
// of 1 ms, plus `--set` for each of `extra`.
inline std::vector<std::string> tiny_filter_run(const std::filesystem::path& out, int steps,
                                                std::vector<std::string> extra) {
  const std::string kase = std::string(FRAZIL_SOURCE_DIR) + "/cases/filter2d/case.toml";
  std::vector<std::string> args{"run",   kase,
                                "--out", out.string(),
                                "--set", "mesh.length=0.02",
                                "--set", "mesh.height=0.01",
                                "--set", "mesh.filter_x=0.01",
                                "--set", "mesh.nx=20",
                                "--set", "mesh.ny=10",
                                "--set", "time.steps=" + std::to_string(steps)};
  for (auto& e : extra) {
    args.push_back("--set");
    args.push_back(std::move(e));
  }
  return args;
}

}  // namespace frazil::app::testing
