// write_file_atomically: temporary name in the same folder, write, flush, close, rename.

#include "io/atomic_file.hpp"

#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <string>
#include <system_error>

#include "core/error.hpp"
#include "core/unfinished_files.hpp"

namespace frazil::io {

void write_file_atomically(const std::filesystem::path& path, std::string_view content) {
  namespace fs = std::filesystem;
  static std::atomic<unsigned> counter{0};
  const fs::path parent = path.parent_path();
  std::error_code ec;
  if (!parent.empty()) {
    fs::create_directories(parent, ec);
    if (ec) {
      throw RunError("cannot create folder " + parent.string() + ": " + ec.message());
    }
  }
  // Hidden temporary beside the target; pid + counter keep concurrent writers apart.
  std::string tmp_name(1, '.');
  tmp_name.append(path.filename().string());
  tmp_name.append(".tmp.");
  tmp_name.append(std::to_string(::getpid()));
  tmp_name.push_back('.');
  tmp_name.append(std::to_string(counter++));
  const fs::path tmp = parent / tmp_name;
  const UnfinishedFile unfinished(tmp);  // removed by a process ended at once by a signal
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) {
      throw RunError("cannot open " + tmp.string() + std::string(" for writing: ") +
                     std::strerror(errno));
    }
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
    out.flush();
    if (!out) {
      out.close();
      fs::remove(tmp, ec);
      throw RunError("cannot write " + path.string() + " (via " + tmp.string() + ")");
    }
  }
  fs::rename(tmp, path, ec);
  if (ec) {
    std::error_code ignored;
    fs::remove(tmp, ignored);
    throw RunError("cannot rename " + tmp.string() + " to " + path.string() + ": " + ec.message());
  }
}

}  // namespace frazil::io
