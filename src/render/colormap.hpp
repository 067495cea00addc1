#pragma once
// Colour maps: scalar value -> colour for field maps, colour bars and coloured particles.
//
// A ColorMap is a look-up table of N = 256 colours, as matplotlib's ListedColormap: a normalised
// parameter t in [0, 1] selects entry floor(t * N) (t = 1 selects the last entry), so that the
// colour bar, the field and the test that maps a pixel back to t all use the same finite set of
// colours. Values are normalised by a ColorRange [lo, hi]; values outside are clamped to the ends
// (a figure convention, the colour bar shows the range) and NaN gets the map's NaN colour.
//
// Maps (by case-file name):
//   viridis   perceptually uniform sequential map (matplotlib, CC0), for non-negative fields
//             such as solid fraction or velocity magnitude;
//   coolwarm  Moreland's diverging map, for signed fields (pressure, a velocity component),
//             used with a range symmetric about zero so that white-grey marks zero.

#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "render/color.hpp"

namespace frazil::render {

// The value range mapped onto the colour map.
struct ColorRange {
  double lo = 0.0;
  double hi = 1.0;
  // t = (v - lo) / (hi - lo), clamped to [0, 1]; NaN stays NaN. A degenerate range (hi == lo)
  // maps every finite value to 0.5.
  double normalise(double v) const;
};

// The range of the finite values (NaN and inf ignored); {0, 1} if there are none. If symmetric,
// the range is [-m, m] with m = max |v|. A constant field gets a degenerate range {c, c}.
ColorRange data_range(const std::vector<double>& values, bool symmetric = false);

class ColorMap {
 public:
  static constexpr int kEntries = 256;

  // Resamples the anchors (equally spaced in t, at least 2) to kEntries colours by linear
  // interpolation; a table of exactly kEntries anchors is used as is.
  ColorMap(std::string name, const std::vector<Rgb>& anchors, Rgb nan_colour);

  static ColorMap viridis();
  static ColorMap coolwarm();
  // A map by its name ("viridis", "coolwarm"); throws InputError listing the valid names.
  static ColorMap by_name(std::string_view name);
  static std::vector<std::string> names();

  const std::string& name() const { return name_; }
  Rgb nan_colour() const { return nan_colour_; }

  // The table index for a normalised parameter t (clamped to [0, 1]); -1 for NaN.
  static int index_of(double t);
  const Rgb& entry(int i) const { return lut_[static_cast<std::size_t>(i)]; }
  // The colour of a normalised parameter t (NaN -> NaN colour).
  Rgb colour(double t) const;
  // The colour of a value within a range.
  Rgb colour(double value, const ColorRange& range) const { return colour(range.normalise(value)); }

  // Inverse look-up for tests and checks: the parameter t = (i + 0.5) / N of the entry nearest
  // to c in RGB (Euclidean), and the distance to that entry through *distance if given.
  double parameter_of(const Rgb& c, double* distance = nullptr) const;

 private:
  std::string name_;
  std::array<Rgb, kEntries> lut_{};
  Rgb nan_colour_;
};

}  // namespace frazil::render
