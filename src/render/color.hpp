#pragma once
// Colours for figures: an RGB triple in [0, 1] and the qualitative palette used for lines and
// legend entries (the "tab10" palette of Tableau/matplotlib, distinct and colour-blind aware).

#include <array>
#include <cstddef>

namespace frazil::render {

// A colour as linear (device) RGB components in [0, 1], the convention of cairo.
struct Rgb {
  double r = 0.0;
  double g = 0.0;
  double b = 0.0;
};

inline constexpr Rgb kBlack{0.0, 0.0, 0.0};
inline constexpr Rgb kWhite{1.0, 1.0, 1.0};
inline constexpr Rgb kGrey{0.5, 0.5, 0.5};
inline constexpr Rgb kAxisColour{0.15, 0.15, 0.15};
inline constexpr Rgb kGridColour{0.88, 0.88, 0.88};

// The i-th colour of the qualitative palette (cycles after 10).
Rgb palette_colour(std::size_t i);

// An Rgb from 8-bit components, e.g. rgb8(31, 119, 180).
constexpr Rgb rgb8(int r, int g, int b) {
  return Rgb{r / 255.0, g / 255.0, b / 255.0};
}

}  // namespace frazil::render
