#pragma once
// Output options shared by every figure: file format, size in pixels, resolution, fonts.
//
// Sizes are in pixels; fonts and line widths are given in points (1 pt = 1/72 in) and converted
// with the resolution, px = pt * dpi / 72, so a figure rendered at a higher dpi keeps its
// proportions. A vector figure (SVG, PDF) has the same layout on a page of
// width_px / dpi by height_px / dpi inches.

#include <string>
#include <string_view>

#include "render/color.hpp"

namespace frazil::render {

enum class ImageFormat { png, svg, pdf };

// "png", "svg" or "pdf"; throws InputError listing the valid names.
ImageFormat image_format_from_name(std::string_view name);
// The file extension without the dot.
const char* extension(ImageFormat format);

struct FigureOptions {
  // Output format; PNG is the quick-look default, SVG/PDF for papers and reports.
  ImageFormat format = ImageFormat::png;
  // Image width in pixels, [64, 20000].
  int width_px = 1200;
  // Image height in pixels, [64, 20000]; 0 = chosen from the content: the map's aspect ratio
  // for field maps (the domain is drawn to scale), 0.6 * width_px for time series.
  int height_px = 0;
  // Resolution in pixels per inch, [20, 2400]: sets the pixel size of fonts and lines.
  double dpi = 150.0;
  // Base font size in points (tick labels; titles are 1.25x, axis labels 1.1x), (0, 100].
  double font_size_pt = 8.0;
  // Font family for cairo's toy text API; DejaVu Sans covers Greek letters and superscripts.
  std::string font_family = "DejaVu Sans";
  // Line width of data lines in points, (0, 50].
  double line_width_pt = 1.25;
  // Background colour of the whole image.
  Rgb background = kWhite;

  // Throws InputError naming the offending field and its allowed range.
  void validate() const;
  // Pixels per point: dpi / 72.
  double px_per_pt() const { return dpi / 72.0; }
};

}  // namespace frazil::render
