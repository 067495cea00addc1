#pragma once
// Reading a ParaView data collection (.pvd, pvd_collection.hpp): its <DataSet> entries in file
// order, with each file as a path resolved against the .pvd's folder, so a results folder can be
// read back (`frazil plot`, `frazil report`).

#include <filesystem>
#include <optional>
#include <vector>

#include "core/types.hpp"

namespace frazil::io {

struct PvdEntry {
  Real time = 0.0;
  int part = 0;
  std::filesystem::path file;  // resolved against the .pvd's folder
};

// InputError naming the file for a missing file, a root that is not a Collection, or an entry
// without a numeric timestep or a file.
std::vector<PvdEntry> read_pvd(const std::filesystem::path& file);

// The entry whose time is nearest `time` (the earlier one on a tie), or nullopt if there is none.
std::optional<PvdEntry> nearest_entry(const std::vector<PvdEntry>& entries, Real time);

}  // namespace frazil::io
