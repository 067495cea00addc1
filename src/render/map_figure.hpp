#pragma once
// Map figures: a 2D domain drawn to scale with, in this order, a cell field (field_map.hpp),
// particles and the contact-force network (particles_plot.hpp), framed by axes in metres, with a
// colour bar for the field (or for coloured particles when there is no field), a force-scale
// legend for the network, a title and the simulation time. render_map() writes one such figure;
// render_map_panel() writes a grid of them (the layout of Maréchal et al. 2014, Figure 3:
// one row per time, solid fraction left and velocity magnitude right).

#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "render/axes.hpp"
#include "render/field_map.hpp"
#include "render/figure_options.hpp"
#include "render/legend.hpp"
#include "render/particles_plot.hpp"

namespace frazil::render {

struct MapFigure {
  std::string title;
  std::optional<double> time;  // s, shown as "t = 0.500 s"
  std::string x_label = "x";
  std::string y_label = "y";
  std::string length_unit = "m";
  // The domain window; default: the mesh's bounding box, else the particles' (with radii),
  // else the network's.
  std::optional<Range> x_range;
  std::optional<Range> y_range;

  // Layers; a null pointer leaves the layer out. The pointed-to data must outlive the call.
  const Polygons2D* mesh = nullptr;
  std::span<const double> values;  // one per mesh cell
  FieldStyle field;
  const ParticleSet* particles = nullptr;
  ParticleStyle particle_style;
  const ForceNetwork* network = nullptr;
  NetworkStyle network_style;
  std::optional<Corner> legend_corner;  // default: the corner hiding the fewest particles/contacts
};

// Where a map was drawn, for callers and tests: the data-to-pixel transform and the colour bar.
struct MapLayout {
  Axes axes;
  std::optional<PixelRect> colorbar;
  std::optional<ColorRange> colour_range;
};

// Draws the map into the `cell` rectangle of a canvas (margins for labels included).
MapLayout draw_map(Canvas& canvas, const PixelRect& cell, const MapFigure& figure);

// The height in pixels a map of `width_px` needs to show its domain to scale.
int map_height_px(const MapFigure& figure, int width_px, const FigureOptions& options);

// Writes one map figure. options.height_px = 0 picks the height from the domain's aspect ratio
// (the frame at most 1.1 x width_px tall; a taller domain also gets a narrower image).
MapLayout render_map(const std::filesystem::path& path, const MapFigure& figure,
                     const FigureOptions& options);

// Writes a grid of maps, row by row, `columns` per row; options.width_px is the whole width and
// height_px = 0 gives every row the height its widest-aspect map needs.
std::vector<MapLayout> render_map_panel(const std::filesystem::path& path,
                                        std::span<const MapFigure> figures, int columns,
                                        const FigureOptions& options);

}  // namespace frazil::render
