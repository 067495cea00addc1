#pragma once
// The temporary files being written at this moment (atomic_file.hpp, io/atomic_file.hpp), so
// that a process ended at once by a second signal (app/interrupt.hpp) removes them instead of
// leaving half-written hidden files beside its outputs.
//
// A fixed table of slots, filled and cleared with atomics and read by
// remove_unfinished_files(), which only calls unlink(2): async-signal-safe. Paths of 4096 bytes
// or more, and files beyond the 64 written at once, are not tracked (they stay behind as
// before, hidden and ignored by every reader).

#include <filesystem>

namespace frazil {

// Tracks one temporary file from before it is created until it is renamed or removed.
class UnfinishedFile {
 public:
  explicit UnfinishedFile(const std::filesystem::path& temporary) noexcept;
  ~UnfinishedFile();
  UnfinishedFile(const UnfinishedFile&) = delete;
  UnfinishedFile& operator=(const UnfinishedFile&) = delete;

 private:
  int slot_;  // -1 if not tracked
};

// unlink(2)s every tracked file; callable from a signal handler.
void remove_unfinished_files() noexcept;

}  // namespace frazil
