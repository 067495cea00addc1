// frazil: the command-line entry point. All the work is in app/cli.cpp (linkable by tests).
#include <cstdio>
#include <iostream>

#include "app/cli.hpp"
#include "core/run_log.hpp"

int main(int argc, char** argv) {
  try {
    frazil::init_console_log();
    return frazil::app::run_cli(argc, argv, frazil::app::default_runners(), std::cout, std::cerr);
  } catch (...) {
    std::fputs("frazil: internal error during start-up\n", stderr);
    return frazil::app::kExitRunFailed;
  }
}
