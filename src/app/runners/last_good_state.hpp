#pragma once
// The state after the last step that went well, for the transient runners (fluid.cpp,
// coupled.cpp, filter.cpp): a checkpoint held in memory, taken before each step. When a step
// fails (divergence, a failed solver, a particle that is non-finite or lost outside the mesh),
// stop() writes it as the run's checkpoint of that step (checkpoint_folder.hpp), has the runner
// set its objects back to it and write its VTK, and returns the error to throw: the step's own
// message, then where the last good state is, after which step and at what time.

#include <filesystem>
#include <functional>
#include <optional>
#include <string_view>

#include "core/error.hpp"
#include "core/types.hpp"
#include "io/checkpoint_file.hpp"

namespace frazil::app {

class LastGoodState {
 public:
  // The state before the next step; its record run.progress starts with the steps done.
  void keep(io::CheckpointFile state) { state_ = std::move(state); }

  // Sets the run's objects back to a checkpoint, writes the VTK of that state if the run writes
  // VTK, and returns the state's time.
  using Restore = std::function<Real(const io::CheckpointFile&)>;

  // After `error` in a step: writes the kept state into results/checkpoints, calls `restore`
  // with it and returns the RunError to throw. `vtk_entries` names the .pvd entries `restore`
  // wrote (empty: none). Without a kept state (a programming error) it returns `error`.
  RunError stop(const std::filesystem::path& results, const RunError& error, const Restore& restore,
                std::string_view vtk_entries) const;

 private:
  std::optional<io::CheckpointFile> state_;
};

}  // namespace frazil::app
