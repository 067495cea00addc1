#pragma once
// A drawing surface for one figure file, on cairo (https://www.cairographics.org).
//
// All drawing is in pixel coordinates, origin at the top-left, y down. A PNG is an ARGB32 image
// surface written when the figure is finished; an SVG or PDF is a vector surface whose page is
// width_px / dpi inches wide, scaled so that the same pixel coordinates apply. The file is
// written under a temporary name and renamed on finish(), so an interrupted run never leaves a
// truncated figure (docs/architecture.md, "Outputs of a run"). Text uses cairo's "toy" text API
// with the family of FigureOptions (UTF-8, so Greek letters and superscripts work).

#include <filesystem>
#include <string>
#include <string_view>

#include "render/color.hpp"
#include "render/figure_options.hpp"

typedef struct _cairo cairo_t;
typedef struct _cairo_surface cairo_surface_t;

namespace frazil::render {

enum class HAlign { left, centre, right };
enum class VAlign { top, middle, baseline, bottom };

struct TextStyle {
  double size_pt = 8.0;
  bool bold = false;
  HAlign h = HAlign::left;
  VAlign v = VAlign::baseline;
  // Counter-clockwise rotation about the anchor point, degrees (90 = reading upwards).
  double angle_deg = 0.0;
  Rgb colour = kAxisColour;
};

class Canvas {
 public:
  // Opens a surface of options.width_px x height_px (height_px must be > 0 here) in
  // options.format that will be written to `path`. Throws InputError for bad options and
  // RunError if cairo cannot create the surface.
  Canvas(std::filesystem::path path, const FigureOptions& options);
  ~Canvas();
  Canvas(const Canvas&) = delete;
  Canvas& operator=(const Canvas&) = delete;

  cairo_t* cr() const { return cr_; }
  double width() const { return options_.width_px; }
  double height() const { return options_.height_px; }
  // Pixels per point.
  double pt() const { return options_.px_per_pt(); }
  const FigureOptions& options() const { return options_; }
  const std::filesystem::path& path() const { return path_; }

  void set_colour(const Rgb& c, double alpha = 1.0) const;
  // Line width given in points.
  void set_line_width_pt(double w_pt) const;

  // Draws text anchored at (x, y) px with the given alignment about the anchor.
  void text(double x, double y, std::string_view s, const TextStyle& style) const;
  // Advance width of the text in pixels.
  double text_width(std::string_view s, const TextStyle& style) const;
  // Height of capital letters (ascent of "0") in pixels at the style's size.
  double text_height(const TextStyle& style) const;
  // A text style of the base font size times `scale`.
  TextStyle font(double scale = 1.0) const;

  // Writes the file (temporary name, then rename). Throws RunError on failure. Idempotent.
  void finish();

 private:
  void select_font(const TextStyle& style) const;

  std::filesystem::path path_;
  std::filesystem::path tmp_path_;
  FigureOptions options_;
  cairo_surface_t* surface_ = nullptr;
  cairo_t* cr_ = nullptr;
  bool finished_ = false;
};

}  // namespace frazil::render
