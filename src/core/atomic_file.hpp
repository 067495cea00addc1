#pragma once
// Atomic file output: an interrupted run never leaves a truncated file behind.
//
// The content goes to a temporary file in the target's folder (".NAME.tmp-PID-N"), which
// commit() flushes, closes and renames over the target; rename(2) within one file system is
// atomic, so readers see either the old file or the complete new one. An AtomicFile destroyed
// without commit() (an exception, an early return) removes its temporary file and leaves the
// target untouched. Safe against the process being killed, not against power loss (no fsync);
// a process ended by a second signal removes its temporary files (unfinished_files.hpp).
//
//   AtomicFile out(results / "fields" / "fields_000010.vtu");
//   out.stream() << header << data;
//   out.commit();                       // throws RunError if anything failed
//
//   write_file_atomically(results / "case.toml", text);

#include <filesystem>
#include <fstream>
#include <string_view>

#include "core/unfinished_files.hpp"

namespace frazil {

class AtomicFile {
 public:
  // Opens the temporary file (binary mode). Throws RunError if it cannot be created.
  explicit AtomicFile(std::filesystem::path target);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::ostream& stream() { return stream_; }
  const std::filesystem::path& target() const { return target_; }
  const std::filesystem::path& temporary() const { return temporary_; }

  // Flushes, closes and renames onto the target. Throws RunError (naming the file and the
  // system's reason) if writing or renaming failed; the temporary file is then removed.
  void commit();

 private:
  void discard() noexcept;

  std::filesystem::path target_;
  std::filesystem::path temporary_;
  UnfinishedFile unfinished_{temporary_};  // before the file exists, until it is gone
  std::ofstream stream_;
  bool committed_ = false;
};

// Writes `content` to `target` atomically.
void write_file_atomically(const std::filesystem::path& target, std::string_view content);

}  // namespace frazil
