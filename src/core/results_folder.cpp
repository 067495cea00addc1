#include "core/results_folder.hpp"

#include <unistd.h>

#include <system_error>

#include <fmt/format.h>

#include "core/error.hpp"

namespace frazil {

std::filesystem::path results_folder_for(const std::string& case_name,
                                         const std::optional<std::filesystem::path>& out) {
  if (out) return *out;
  return std::filesystem::path("results") / case_name;
}

void create_results_folder(const std::filesystem::path& folder) {
  std::error_code ec;
  std::filesystem::create_directories(folder, ec);
  if (ec) {
    throw RunError(
        fmt::format("cannot create the results folder '{}': {}", folder.string(), ec.message()));
  }
  if (!std::filesystem::is_directory(folder, ec)) {
    throw RunError(
        fmt::format("the results folder '{}' exists but is not a folder", folder.string()));
  }
  if (::access(folder.c_str(), W_OK) != 0) {
    throw RunError(fmt::format("the results folder '{}' is not writable", folder.string()));
  }
}

}  // namespace frazil
