#include "app/runners/last_good_state.hpp"

#include <cstdint>

#include <fmt/format.h>

#include "io/checkpoint_folder.hpp"

namespace frazil::app {

RunError LastGoodState::stop(const std::filesystem::path& results, const RunError& error,
                             const Restore& restore, std::string_view vtk_entries) const {
  if (!state_) return error;
  const std::int64_t step = state_->integers("run.progress").front();
  const std::filesystem::path file = io::write_checkpoint(results, step, *state_);
  const Real time = restore(*state_);
  return RunError(fmt::format(
      "{}\nthe last good state, after step {} (t = {:.6g} s), is written: checkpoint {}{}{}",
      error.what(), step, time, file.string(), vtk_entries.empty() ? "" : " and ", vtk_entries));
}

}  // namespace frazil::app
