#pragma once
// Legends: a boxed list of (symbol, label) entries placed in a corner of a plot frame.
// Symbols: a line sample (time series), a filled disk (particles) or a horizontal bar of a given
// width (contact-force scale: the bar is drawn at the width a force of that size gets).

#include <array>
#include <string>
#include <vector>

#include "render/axes.hpp"
#include "render/canvas.hpp"

namespace frazil::render {

enum class LegendSymbol { line, disk, bar };

struct LegendEntry {
  std::string label;
  Rgb colour = kBlack;
  LegendSymbol symbol = LegendSymbol::line;
  double width_pt = 1.25;  // line width, disk diameter or bar width (points)
  bool dashed = false;
};

enum class Corner { top_left, top_right, bottom_left, bottom_right };

// The rectangle the legend would occupy at `corner`.
PixelRect legend_box(Canvas& canvas, const PixelRect& frame,
                     const std::vector<LegendEntry>& entries, Corner corner,
                     const std::string& heading = {});
// The corner whose legend box covers the fewest of the given points (pixels); ties go to
// top-right, then top-left, bottom-right, bottom-left.
Corner least_covered_corner(Canvas& canvas, const PixelRect& frame,
                            const std::vector<LegendEntry>& entries,
                            const std::vector<std::array<double, 2>>& points,
                            const std::string& heading = {});

// Draws the legend inside `frame` at `corner` (white box, thin grey border) and returns its
// rectangle. Nothing is drawn for an empty list.
PixelRect draw_legend(Canvas& canvas, const PixelRect& frame,
                      const std::vector<LegendEntry>& entries, Corner corner,
                      const std::string& heading = {});

}  // namespace frazil::render
