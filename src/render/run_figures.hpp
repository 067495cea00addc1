#pragma once
// The quick-look figures of a run, drawn from the files in its results folder, so that
// `frazil plot RESULTS_DIR` can redraw them (another style, format or size) without re-running.
//
// Inputs (docs/architecture.md, "Outputs of a run"; docs/figures/README.md):
//   RESULTS_DIR/series.csv                    columns by name: time, pressure_drop, flow_rate,
//                                             injected, in_domain, captured, escaped (each
//                                             figure uses the columns present; time is needed)
//   RESULTS_DIR/figures/data/snapshot_*.txt   figure_data.hpp snapshots at the figure times
// Outputs, in RESULTS_DIR/figures/ (extension from the format):
//   pressure_drop.<ext>        pressure drop (left axis) and flow rate (right axis) over time
//   particle_counts.<ext>      injected, in domain, captured, escaped over time
//   <field>_t<time>.<ext>      one map per snapshot and field (default fields: solid_fraction,
//                              velocity_magnitude), the same colour range at every time
//   contacts_t<time>.<ext>     particles and the contact-force network (paper's Figure 4)
//   fields_panel.<ext>         all snapshots, one row per time, one column per field
//                              (paper's Figure 3)

#include <filesystem>
#include <string>
#include <vector>

#include "render/csv_table.hpp"
#include "render/figure_data.hpp"
#include "render/figure_options.hpp"

namespace frazil::render {

struct RunFigureOptions {
  FigureOptions figure;  // format, width, dpi, fonts (height 0 = automatic)
  // Cell fields drawn as maps, in panel column order; fields missing from a snapshot are skipped.
  std::vector<std::string> fields{"solid_fraction", "velocity_magnitude"};
  bool series = true;    // pressure_drop and particle_counts from series.csv
  bool maps = true;      // one map per snapshot and field
  bool contacts = true;  // contact-network figure per snapshot (if it has particles)
  bool panel = true;     // fields_panel with all snapshots
  bool show_edges = false;
  // The snapshot's particles drawn over each field map too (a 3D cut: the particles it meets).
  bool particles_on_maps = false;
  // Shown after each title, e.g. the case name: "Solid fraction — filter_2d".
  std::string case_name;
  // Unit of series.csv's flow_rate: "m³/s" in 3D, "m²/s" (per unit depth) for a 2D run.
  std::string flow_rate_unit = "m³/s";
};

// Title, symbol, unit and colour map used for a field name ("solid_fraction" -> "Solid fraction",
// "α", viridis from 0); unknown names get their own name and viridis.
struct FieldPresentation {
  std::string title;
  std::string symbol;
  std::string colormap = "viridis";
  bool from_zero = false;  // colour range starts at 0 (non-negative quantities)
  bool symmetric = false;  // signed quantity: range symmetric about 0 (diverging map)
};
FieldPresentation field_presentation(const std::string& name);

// Draws the figures of one snapshot list and/or series table into `figures_dir`; returns the
// files written. Used by redraw_figures() and directly by a run at its end.
std::vector<std::filesystem::path> draw_run_figures(const std::filesystem::path& figures_dir,
                                                    const std::vector<Snapshot>& snapshots,
                                                    const CsvTable* series,
                                                    const RunFigureOptions& options);

// Reads RESULTS_DIR's series.csv and figures/data/snapshot_*.txt (either may be missing, not
// both: InputError) and writes the figures into RESULTS_DIR/figures/; returns the files written.
std::vector<std::filesystem::path> redraw_figures(const std::filesystem::path& results_dir,
                                                  const RunFigureOptions& options);
// The same with default options (PNG, 1200 px wide, 150 dpi).
std::vector<std::filesystem::path> redraw_figures(const std::filesystem::path& results_dir);

}  // namespace frazil::render
