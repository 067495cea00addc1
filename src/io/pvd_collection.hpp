#pragma once
// ParaView data collection (.pvd): a time series of .vtu/.vtp files
// (<Collection><DataSet timestep=".." part=".." file=".."/>...). The whole file is rewritten
// atomically after each added step, so it is always complete and readable while a run goes on.

#include <filesystem>
#include <string>
#include <vector>

#include "core/types.hpp"

namespace frazil::io {

class PvdCollection {
 public:
  struct Entry {
    Real time;
    int part;
    std::string file;  // relative to the .pvd's folder when possible
  };

  explicit PvdCollection(std::filesystem::path path);

  // Records `file` (absolute, or relative to the .pvd's folder) at `time` and rewrites the .pvd.
  void add(Real time, const std::filesystem::path& file, int part = 0);
  const std::vector<Entry>& entries() const { return entries_; }
  const std::filesystem::path& path() const { return path_; }
  std::string content() const;

 private:
  std::filesystem::path path_;
  std::vector<Entry> entries_;
};

}  // namespace frazil::io
