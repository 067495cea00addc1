#pragma once
// Every figure of a results folder, redrawn from the run's own files (`frazil plot`):
//   series.csv                   pressure_drop and particle_counts (run_figures.hpp), with the
//                                columns present
//   fields.pvd, particles.pvd,   the maps at the chosen snapshot times (each the nearest saved
//   contacts.pvd                 one): the cell fields (solid_fraction and velocity_magnitude,
//                                else velocity_magnitude and pressure), the contact network and
//                                the panel of all times; a 3D run's maps are the cut of a plane
//                                (vtk_snapshot.hpp; default its mid-plane), with the particles
//                                it meets drawn over the fields
//   deposit_<name>.pvd           deposit_<name>: the deposit thickness map of a filter zone at
//                                the last snapshot drawn (deposit_map_figures.hpp)
//   monitors/<name>.csv          monitor_<name>[_k] (monitor_figures.hpp)
// into RESULTS/figures/. Nothing else is read: figures/ may be gone.

#include <filesystem>
#include <optional>
#include <vector>

#include "render/deposit_map_figures.hpp"
#include "render/plane_cut.hpp"
#include "render/run_figures.hpp"

namespace frazil::render {

struct ResultsPlotOptions {
  RunFigureOptions figures;   // format, size, case name (flow_rate_unit is set from the run)
  std::vector<double> times;  // snapshot times wanted (the nearest saved of each)
  bool all_times = false;     // every saved snapshot
  // 3D runs: the cut is normal to this axis (0, 1, 2) through the grid's centre, or at
  // plane_offset along it; default: mid_plane() of the grid.
  std::optional<int> plane_axis;
  std::optional<double> plane_offset;
  std::filesystem::path out_dir;  // where the figures go; empty: RESULTS/figures
  bool monitors = true;           // the monitor figures too
  bool deposit_maps = true;       // the deposit thickness maps too
};

struct ResultsPlot {
  std::vector<std::filesystem::path> files;
  std::vector<double> snapshot_times;  // the saved times drawn
  bool three_d = false;
  std::optional<CutPlane> plane;         // the cut drawn (3D)
  std::vector<std::string> fields;       // the cell fields of the maps, in panel order
  std::vector<DepositMap> deposit_maps;  // drawn, their figures also in files
};

// The saved snapshot times of a results folder (fields.pvd, else particles.pvd), in order;
// empty if it has neither.
std::vector<double> saved_snapshot_times(const std::filesystem::path& results);

// Draws the figures. With no times and not all_times, the last saved snapshot is drawn.
// InputError if the folder does not exist or holds none of the files above.
ResultsPlot plot_results(const std::filesystem::path& results, const ResultsPlotOptions& options);

}  // namespace frazil::render
