#pragma once
// Writes what a snapshot of the coupled filter run shows: the VTK files ParaView opens
// (fields/*.vtu, particles/*.vtp, contacts/*.vtp and their .pvd collections) and the figure
// data that render/ draws the quick-look figures from (figures/data/snapshot_*.txt).
// Coupling sits below io and render, so it hands plain arrays; this is the join.

#include <filesystem>
#include <vector>

#include "app/run_settings.hpp"
#include "coupling/filter_case.hpp"
#include "io/pvd_collection.hpp"

namespace frazil::app {

class SnapshotOutput {
 public:
  // The entries of the .pvd collections (fields, particles, contacts: one per VTK snapshot).
  struct Collections {
    std::vector<io::PvdCollection::Entry> fields, particles, contacts;
  };

  explicit SnapshotOutput(const std::filesystem::path& results);
  // Continues the collections of an earlier run (a restart) from their entries at its
  // checkpoint: the .pvd files are rewritten with these, and entries written after dropped.
  SnapshotOutput(const std::filesystem::path& results, const Collections& resumed);
  Collections collections() const;
  // VTK files of the fields, particles and contact network at this snapshot.
  void write_vtk(const coupling::FilterSnapshot& snapshot);
  // Figure data (polygons, solid fraction, velocity magnitude, particles, contacts).
  void write_figure_data(const coupling::FilterSnapshot& snapshot);

 private:
  std::filesystem::path results_;
  io::PvdCollection fields_, particles_, contacts_;
  int count_ = 0;
};

// Whether t is one of output.figure_times (within dt/2).
bool is_figure_time(const RunSettings& run, Real t, Real dt);

// A restart from time `t`: the figure data the earlier run wrote after t, and at t when that
// was only the end of its run (not a figure time), would show in this run's figures; they go,
// with the figures drawn from them (named <field>_t<time, %.3f>.<ext> by render/run_figures.cpp).
void drop_figures_after(const std::filesystem::path& results, const RunSettings& run, Real t,
                        Real dt);

}  // namespace frazil::app
