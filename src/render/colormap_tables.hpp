#pragma once
// Published colour-map tables (data only; see the .cpp files for sources and licences).

#include <array>

#include "render/color.hpp"

namespace frazil::render::tables {

// matplotlib's viridis, 256 entries (viridis_table.cpp).
extern const std::array<Rgb, 256> kViridis;

// Kenneth Moreland's "cool to warm" diverging map, 33 anchors at t = i/32 (coolwarm_table.cpp).
extern const std::array<Rgb, 33> kCoolWarm;

}  // namespace frazil::render::tables
