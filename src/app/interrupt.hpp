#pragma once
// SIGINT and SIGTERM during a transient run. While an InterruptHandler lives, the first signal
// only sets a flag: the run finishes its step, writes a checkpoint and its outputs and throws
// RunInterrupted, which `frazil` turns into exit code 128 + signal (130, 143) and a message
// with the command that continues the run. A second signal ends the process at once with the
// code of the signal it handles last (two signals at once may be handled in either order);
// every output file is written atomically or row by row (series.csv), so none is left
// truncated, the temporary files of writes in progress are removed (core/unfinished_files.hpp),
// and the last complete checkpoint stays.

#include <filesystem>
#include <stdexcept>
#include <string>

namespace frazil::app {

class InterruptHandler {
 public:
  // Installs the handlers (and clears an earlier request).
  InterruptHandler();
  // Restores the handlers that were there before.
  ~InterruptHandler();
  InterruptHandler(const InterruptHandler&) = delete;
  InterruptHandler& operator=(const InterruptHandler&) = delete;

  // The signal received since installation, or 0.
  static int requested();
};

// "SIGINT", "SIGTERM", or "signal N".
std::string signal_name(int signal);

// A run stopped by a signal after writing its checkpoint.
class RunInterrupted : public std::runtime_error {
 public:
  // `what` says where the run stopped; `continue_with` is the command that continues it.
  RunInterrupted(int signal, const std::string& what, std::string continue_with = {});
  int signal() const { return signal_; }
  int exit_code() const { return 128 + signal_; }
  const std::string& continue_with() const { return continue_with_; }

 private:
  int signal_;
  std::string continue_with_;
};

}  // namespace frazil::app
