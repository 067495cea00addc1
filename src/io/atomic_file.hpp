#pragma once
// Atomic file output (docs/architecture.md, "Outputs of a run"): the content is written to a
// temporary file in the same folder and renamed over the target, so a reader or an interrupted
// run never sees a truncated file (rename(2) is atomic within one file system).

#include <filesystem>
#include <string_view>

namespace frazil::io {

// Writes `content` to `path` atomically; creates missing parent folders. Throws
// frazil::RunError naming the file on any failure (the temporary file is removed).
void write_file_atomically(const std::filesystem::path& path, std::string_view content);

}  // namespace frazil::io
