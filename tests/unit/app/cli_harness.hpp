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
  for (const std::string& a : args) command += " " + shell_quote(a);
  command += " >" + shell_quote(out_file.string()) + " 2>" + shell_quote(err_file.string());
  const int status = std::system(command.c_str());
  CliResult result;
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  result.out = slurp(out_file);
  result.err = slurp(err_file);
  std::filesystem::remove(out_file);
  std::filesystem::remove(err_file);
  return result;
}

}  // namespace frazil::app::testing
