#pragma once
// Ghia, Ghia & Shin (1982), J. Comput. Phys. 48, 387-411, Tables I and II: centreline
// velocities of the lid-driven cavity (lid speed 1), as transcribed in references.md §1.
// Used by the app (kind cavity) and the verification tests (tests/verification/fluid).

#include <array>

namespace frazil::app::reference {

struct GhiaPoint {
  double coord, re100, re1000;
};

// u(0.5, y), interior points (walls excluded).
inline constexpr std::array<GhiaPoint, 15> kGhiaU{{
    {0.9766, 0.84123, 0.65928},
    {0.9688, 0.78871, 0.57492},
    {0.9609, 0.73722, 0.51117},
    {0.9531, 0.68717, 0.46604},
    {0.8516, 0.23151, 0.33304},
    {0.7344, 0.00332, 0.18719},
    {0.6172, -0.13641, 0.05702},
    {0.5000, -0.20581, -0.06080},
    {0.4531, -0.21090, -0.10648},
    {0.2813, -0.15662, -0.27805},
    {0.1719, -0.10150, -0.38289},
    {0.1016, -0.06434, -0.29730},
    {0.0703, -0.04775, -0.22220},
    {0.0625, -0.04192, -0.20196},
    {0.0547, -0.03717, -0.18109},
}};

// v(x, 0.5), interior points.
inline constexpr std::array<GhiaPoint, 15> kGhiaV{{
    {0.9688, -0.05906, -0.21388},
    {0.9609, -0.07391, -0.27669},
    {0.9531, -0.08864, -0.33714},
    {0.9453, -0.10313, -0.39188},
    {0.9063, -0.16914, -0.51550},
    {0.8594, -0.22445, -0.42665},
    {0.8047, -0.24533, -0.31966},
    {0.5000, 0.05454, 0.02526},
    {0.2344, 0.17527, 0.32235},
    {0.2266, 0.17507, 0.33075},
    {0.1563, 0.16077, 0.37095},
    {0.0938, 0.12317, 0.32627},
    {0.0781, 0.10890, 0.30353},
    {0.0703, 0.10091, 0.29012},
    {0.0625, 0.09233, 0.27485},
}};

}  // namespace frazil::app::reference
