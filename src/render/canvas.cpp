#include "render/canvas.hpp"

#include <cairo-pdf.h>
#include <cairo-svg.h>
#include <cairo.h>

#include <cmath>
#include <numbers>
#include <string>
#include <system_error>

#include "core/error.hpp"

namespace frazil::render {

namespace {

void check_range(bool ok, const std::string& what) {
  if (!ok) throw InputError("figure option " + what);
}

}  // namespace

ImageFormat image_format_from_name(std::string_view name) {
  if (name == "png") return ImageFormat::png;
  if (name == "svg") return ImageFormat::svg;
  if (name == "pdf") return ImageFormat::pdf;
  throw InputError("unknown figure format '" + std::string(name) + "' (valid: png, svg, pdf)");
}

const char* extension(ImageFormat format) {
  switch (format) {
    case ImageFormat::svg:
      return "svg";
    case ImageFormat::pdf:
      return "pdf";
    case ImageFormat::png:
      break;
  }
  return "png";
}

void FigureOptions::validate() const {
  check_range(width_px >= 64 && width_px <= 20000,
              "width_px = " + std::to_string(width_px) + " is outside [64, 20000]");
  check_range(height_px == 0 || (height_px >= 64 && height_px <= 20000),
              "height_px = " + std::to_string(height_px) + " is outside [64, 20000] (or 0 = auto)");
  check_range(dpi >= 20.0 && dpi <= 2400.0,
              "dpi = " + std::to_string(dpi) + " is outside [20, 2400]");
  check_range(font_size_pt > 0.0 && font_size_pt <= 100.0,
              "font_size_pt = " + std::to_string(font_size_pt) + " is outside (0, 100]");
  check_range(line_width_pt > 0.0 && line_width_pt <= 50.0,
              "line_width_pt = " + std::to_string(line_width_pt) + " is outside (0, 50]");
  check_range(!font_family.empty(), "font_family is empty");
}

Canvas::Canvas(std::filesystem::path path, const FigureOptions& options)
    : path_(std::move(path)), options_(options) {
  options_.validate();
  if (options_.height_px <= 0) {
    throw InputError("figure option height_px must be resolved (> 0) before opening a canvas");
  }
  tmp_path_ = path_;
  tmp_path_ += ".tmp";
  const double w = options_.width_px;
  const double h = options_.height_px;
  const double pt_per_px = 72.0 / options_.dpi;
  switch (options_.format) {
    case ImageFormat::png:
      surface_ =
          cairo_image_surface_create(CAIRO_FORMAT_ARGB32, options_.width_px, options_.height_px);
      break;
    case ImageFormat::svg:
      surface_ = cairo_svg_surface_create(tmp_path_.c_str(), w * pt_per_px, h * pt_per_px);
      break;
    case ImageFormat::pdf:
      surface_ = cairo_pdf_surface_create(tmp_path_.c_str(), w * pt_per_px, h * pt_per_px);
      break;
  }
  if (cairo_surface_status(surface_) != CAIRO_STATUS_SUCCESS) {
    const std::string why = cairo_status_to_string(cairo_surface_status(surface_));
    cairo_surface_destroy(surface_);
    throw RunError("cannot create figure surface for " + path_.string() + ": " + why);
  }
  cr_ = cairo_create(surface_);
  if (options_.format != ImageFormat::png) cairo_scale(cr_, pt_per_px, pt_per_px);

  cairo_font_options_t* fo = cairo_font_options_create();
  cairo_font_options_set_antialias(fo, CAIRO_ANTIALIAS_GRAY);
  cairo_font_options_set_hint_metrics(fo, CAIRO_HINT_METRICS_OFF);
  cairo_font_options_set_hint_style(fo, CAIRO_HINT_STYLE_SLIGHT);
  cairo_set_font_options(cr_, fo);
  cairo_font_options_destroy(fo);

  set_colour(options_.background);
  cairo_paint(cr_);
  cairo_set_line_join(cr_, CAIRO_LINE_JOIN_ROUND);
}

Canvas::~Canvas() {
  if (cr_) cairo_destroy(cr_);
  if (surface_) {
    if (!finished_) cairo_surface_finish(surface_);
    cairo_surface_destroy(surface_);
  }
  if (!finished_) {
    std::error_code ec;
    std::filesystem::remove(tmp_path_, ec);
  }
}

void Canvas::set_colour(const Rgb& c, double alpha) const {
  cairo_set_source_rgba(cr_, c.r, c.g, c.b, alpha);
}

void Canvas::set_line_width_pt(double w_pt) const {
  cairo_set_line_width(cr_, w_pt * pt());
}

TextStyle Canvas::font(double scale) const {
  TextStyle s;
  s.size_pt = options_.font_size_pt * scale;
  return s;
}

void Canvas::select_font(const TextStyle& style) const {
  cairo_select_font_face(cr_, options_.font_family.c_str(), CAIRO_FONT_SLANT_NORMAL,
                         style.bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr_, style.size_pt * pt());
}

double Canvas::text_width(std::string_view s, const TextStyle& style) const {
  select_font(style);
  const std::string str(s);
  cairo_text_extents_t ext;
  cairo_text_extents(cr_, str.c_str(), &ext);
  return ext.x_advance;
}

double Canvas::text_height(const TextStyle& style) const {
  select_font(style);
  cairo_text_extents_t ext;
  cairo_text_extents(cr_, "0", &ext);
  return -ext.y_bearing;
}

void Canvas::text(double x, double y, std::string_view s, const TextStyle& style) const {
  if (s.empty()) return;
  select_font(style);
  const std::string str(s);
  cairo_text_extents_t ext;
  cairo_text_extents(cr_, str.c_str(), &ext);
  const double cap = text_height(style);
  double dx = 0.0;
  if (style.h == HAlign::centre) dx = -0.5 * ext.x_advance;
  if (style.h == HAlign::right) dx = -ext.x_advance;
  double dy = 0.0;
  if (style.v == VAlign::top) dy = cap;
  if (style.v == VAlign::middle) dy = 0.5 * cap;
  if (style.v == VAlign::bottom) dy = -0.25 * cap;  // clear of descenders
  cairo_save(cr_);
  cairo_translate(cr_, x, y);
  if (style.angle_deg != 0.0) cairo_rotate(cr_, -style.angle_deg * std::numbers::pi / 180.0);
  cairo_move_to(cr_, dx, dy);
  set_colour(style.colour);
  cairo_show_text(cr_, str.c_str());
  cairo_new_path(cr_);
  cairo_restore(cr_);
}

void Canvas::finish() {
  if (finished_) return;
  cairo_status_t status = cairo_status(cr_);
  if (status == CAIRO_STATUS_SUCCESS) {
    if (options_.format == ImageFormat::png) {
      cairo_surface_flush(surface_);
      status = cairo_surface_write_to_png(surface_, tmp_path_.c_str());
    } else {
      cairo_surface_finish(surface_);
      status = cairo_surface_status(surface_);
    }
  }
  finished_ = true;
  if (status != CAIRO_STATUS_SUCCESS) {
    std::error_code ec;
    std::filesystem::remove(tmp_path_, ec);
    throw RunError("cannot write figure " + path_.string() + ": " + cairo_status_to_string(status));
  }
  std::error_code ec;
  std::filesystem::rename(tmp_path_, path_, ec);
  if (ec) throw RunError("cannot rename figure to " + path_.string() + ": " + ec.message());
}

}  // namespace frazil::render
