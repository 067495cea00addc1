#pragma once
// The deposit thickness maps of a results folder (deposit_<name>.pvd, one .vtp of the filter
// zone's faces per snapshot with the cell arrays deposit_thickness and area; written by the
// coupled runner, app/runners/deposit_map_output.hpp), drawn as deposit_<name>.<ext>:
//   3D  the zone's faces projected on the plane normal to the zone's mean normal (area-weighted
//       mean of the faces' normals; the two other coordinate axes when it is one of them), each
//       filled with the colour of its thickness (mm, from 0)
//   2D  the thickness (mm) against the position along the zone: the coordinate, x or y, along
//       which the zone's faces spread most; each face drawn as a step over its extent
// The title gives the area-weighted mean over the zone, the monitor's thickness_mean.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "io/vtk_reader.hpp"
#include "render/figure_options.hpp"

namespace frazil::render {

struct DepositMap {
  std::string name;              // the deposit monitor
  std::filesystem::path pvd;     // RESULTS/deposit_<name>.pvd
  double time = 0.0;             // of the entry drawn
  std::filesystem::path file;    // the .vtp drawn
  double mean = 0.0, max = 0.0;  // m, area-weighted mean and largest face thickness
  std::filesystem::path figure;  // the figure written
};

// The deposit_<name>.pvd of a results folder, sorted by name.
std::vector<std::filesystem::path> deposit_map_collections(const std::filesystem::path& results);

// The area-weighted mean of deposit_thickness over the faces of a map (its `area` array);
// InputError naming `source` if an array is missing or of the wrong size.
double deposit_map_mean(const io::VtkDataSet& map, const std::string& source);

// Draws every map of the folder at the entry nearest `time` (default: the last one) into
// `directory`, with `case_name` in the titles. Returns what it drew.
std::vector<DepositMap> draw_deposit_maps(const std::filesystem::path& results,
                                          const std::filesystem::path& directory,
                                          const FigureOptions& options,
                                          const std::string& case_name,
                                          std::optional<double> time = std::nullopt);

}  // namespace frazil::render
