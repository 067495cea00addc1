#include "app/cli.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <CLI/CLI.hpp>

#include "app/commands/commands.hpp"
#include "app/interrupt.hpp"
#include "core/config_reader.hpp"
#include "core/error.hpp"
#include "core/suggest.hpp"
#include "frazil/version.hpp"

namespace frazil::app {
namespace {

// CLI11 reports a word that names no command as "A subcommand is required"; say which word.
std::string unknown_command(CLI::App& app, int argc, const char* const* argv) {
  if (argc < 2 || argv[1][0] == '-') return {};
  std::vector<std::string> names;
  for (const CLI::App* command : app.get_subcommands([](CLI::App*) { return true; })) {
    if (command->get_name() == argv[1]) return {};
    names.push_back(command->get_name());
  }
  const std::optional<std::string> near = closest_match(argv[1], names);
  return fmt::format("unknown command '{}'{}; the commands are {}", argv[1],
                     near ? " (did you mean '" + *near + "'?)" : "", fmt::join(names, ", "));
}

int report_command_line_error(CLI::App& app, const CLI::ParseError& error, int argc,
                              const char* const* argv, std::ostream& out, std::ostream& err) {
  if (error.get_exit_code() == 0) return app.exit(error, out, err);  // --help, --version
  const std::string unknown = unknown_command(app, argc, argv);
  err << fmt::format("frazil: error: {} (see frazil --help)\n",
                     unknown.empty() ? std::string(error.what()) : unknown);
  return kExitInvalidInput;
}

}  // namespace

int run_cli(int argc, const char* const* argv, const RunnerRegistry& runners, std::ostream& out,
            std::ostream& err) {
  try {
    CLI::App app("frazil: Euler-Lagrange simulation of ice particles clogging filters in fuel",
                 "frazil");
    app.set_version_flag("--version", fmt::format("frazil {} (git {})", kVersion, kGitHash));
    app.require_subcommand(1);
    const CommandContext context{runners, out, err};
    add_run_command(app, context);
    add_check_command(app, context);
    add_schema_command(app, context);
    add_mesh_command(app, context);
    add_plot_command(app, context);
    add_report_command(app, context);
    add_compare_command(app, context);
    try {
      app.parse(argc, argv);
    } catch (const CLI::ParseError& error) {
      return report_command_line_error(app, error, argc, argv, out, err);
    }
    return kExitOk;
  } catch (const RunInterrupted& stop) {
    err << "frazil: " << stop.what() << "\n";
    if (!stop.continue_with().empty())
      err << "frazil: continue with: " << stop.continue_with() << "\n";
    return stop.exit_code();
  } catch (const config::CaseError& error) {
    for (const config::Diagnostic& d : error.diagnostics()) err << d.to_string() << '\n';
    return kExitInvalidInput;
  } catch (const InputError& error) {
    err << (error.where().file.empty() ? "frazil: " : "") << error.what() << '\n';
    return kExitInvalidInput;
  } catch (const RunError& error) {
    err << "frazil: error: " << error.what() << '\n';
    return kExitRunFailed;
  } catch (const std::exception& error) {
    err << "frazil: internal error: " << error.what() << '\n';
    return kExitRunFailed;
  } catch (...) {
    err << "frazil: internal error: unknown exception\n";
    return kExitRunFailed;
  }
}

}  // namespace frazil::app
