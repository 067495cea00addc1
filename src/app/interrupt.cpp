#include "app/interrupt.hpp"

#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstring>

#include "core/unfinished_files.hpp"

namespace frazil::app {
namespace {

std::atomic<int> g_signal{0};
static_assert(std::atomic<int>::is_always_lock_free, "the signal handler needs a lock-free flag");

struct sigaction g_previous_int, g_previous_term;

// Async-signal-safe: an atomic, write(2), unlink(2) and _exit(2) only.
void on_signal(int signal) {
  if (g_signal.exchange(signal) != 0) {
    constexpr char kNow[] = "\nfrazil: second signal: stopping now\n";
    [[maybe_unused]] const auto n = ::write(STDERR_FILENO, kNow, sizeof kNow - 1);
    remove_unfinished_files();  // no half-written temporary file stays beside the outputs
    ::_exit(128 + signal);
  }
  constexpr char kSoon[] =
      "\nfrazil: stopping after this step to write a checkpoint (a second signal stops at "
      "once)\n";
  [[maybe_unused]] const auto n = ::write(STDERR_FILENO, kSoon, sizeof kSoon - 1);
}

}  // namespace

InterruptHandler::InterruptHandler() {
  g_signal = 0;
  struct sigaction action;
  std::memset(&action, 0, sizeof action);
  action.sa_handler = on_signal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;  // system calls in progress go on: the step finishes
  ::sigaction(SIGINT, &action, &g_previous_int);
  ::sigaction(SIGTERM, &action, &g_previous_term);
}

InterruptHandler::~InterruptHandler() {
  ::sigaction(SIGINT, &g_previous_int, nullptr);
  ::sigaction(SIGTERM, &g_previous_term, nullptr);
  g_signal = 0;
}

int InterruptHandler::requested() {
  return g_signal.load();
}

std::string signal_name(int signal) {
  if (signal == SIGINT) return "SIGINT";
  if (signal == SIGTERM) return "SIGTERM";
  return "signal " + std::to_string(signal);
}

RunInterrupted::RunInterrupted(int signal, const std::string& what, std::string continue_with)
    : std::runtime_error(what), signal_(signal), continue_with_(std::move(continue_with)) {}

}  // namespace frazil::app
