#pragma once
// Figure inputs stored with a run, so that figures can be redrawn from a results folder without
// re-running (`frazil plot RESULTS_DIR`, see run_figures.hpp).
//
// A snapshot holds what the map figures of one time need: the 2D mesh (or the planar cut of a
// 3D mesh) as polygons, cell fields by name, particles (centre, radius, optional value) and the
// contact-force network. It is written as a plain text file under
//   results/<case>/figures/data/snapshot_<time>.txt      (snapshot_file_name())
// in this line-oriented format (tokens separated by spaces; names and units contain no spaces):
//
//   frazil-figure-data 1
//   time <t, s>
//   points <n>            then n lines "x y"                     (m)
//   cells <m>             then m lines "k i_0 ... i_{k-1}"       (polygon point indices)
//   field <name> <unit>   then m lines, one value per cell       (any number of fields)
//   particles <n> <quantity|-> <unit|->   then n lines "x y r [value]" (value if quantity != -)
//   contacts <n> <unit>   then n lines "x0 y0 x1 y1 force"
//   end
//
// Blocks after "time" are optional except that "field" needs "cells". Numbers are written with
// 9 significant digits. The file is written under a temporary name and renamed.

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "render/field_map.hpp"
#include "render/particles_plot.hpp"

namespace frazil::render {

struct CellField {
  std::string name;  // e.g. "solid_fraction", "velocity_magnitude" (architecture.md names)
  std::string unit;  // e.g. "-", "m/s"
  std::vector<double> values;
};

struct Snapshot {
  double time = 0.0;
  Polygons2D mesh;
  std::vector<CellField> fields;
  ParticleSet particles;
  std::string particle_quantity = "-";  // what particles.value holds; "-" = no values
  std::string particle_unit = "-";
  ForceNetwork contacts;
  std::string force_unit = "N";
  // The names of the map's axes (the in-plane axes of a 3D cut; not stored in the file).
  std::string x_label = "x";
  std::string y_label = "y";

  // The field of that name, or nullptr.
  const CellField* find_field(std::string_view name) const;
};

// "snapshot_<time>.txt" with the time in seconds, fixed width, so names sort by time.
std::string snapshot_file_name(double time);

// Writes (temporary name, then rename). InputError for inconsistent data or names with spaces,
// RunError if the file cannot be written.
void write_snapshot(const std::filesystem::path& path, const Snapshot& snapshot);
// Reads; InputError "FILE:LINE:COL: ..." on malformed content.
Snapshot read_snapshot(const std::filesystem::path& path);

}  // namespace frazil::render
