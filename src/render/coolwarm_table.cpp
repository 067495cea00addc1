// The "cool to warm" diverging colour map of K. Moreland, "Diverging Color Maps for Scientific
// Visualization", ISVC 2009, LNCS 5876, pp. 92-103 (table of 33 samples in 8-bit sRGB, blue
// (59,76,192) through neutral grey (221,221,221) to red (180,4,38)). The map is built in the
// Msh colour space so that lightness rises and falls symmetrically about the neutral midpoint: the
// default map of ParaView for signed fields. Between samples we interpolate linearly in RGB.

#include "render/colormap_tables.hpp"

namespace frazil::render::tables {

const std::array<Rgb, 33> kCoolWarm = {{
    rgb8(59, 76, 192),   rgb8(68, 90, 204),   rgb8(77, 104, 215),  rgb8(87, 117, 225),
    rgb8(98, 130, 234),  rgb8(108, 142, 241), rgb8(119, 154, 247), rgb8(130, 165, 251),
    rgb8(141, 176, 254), rgb8(152, 185, 255), rgb8(163, 194, 255), rgb8(174, 201, 253),
    rgb8(184, 208, 249), rgb8(194, 213, 244), rgb8(204, 217, 238), rgb8(213, 219, 230),
    rgb8(221, 221, 221), rgb8(229, 216, 209), rgb8(236, 211, 197), rgb8(241, 204, 185),
    rgb8(245, 196, 173), rgb8(247, 187, 160), rgb8(247, 177, 148), rgb8(247, 166, 135),
    rgb8(244, 154, 123), rgb8(241, 141, 111), rgb8(236, 127, 99),  rgb8(229, 112, 88),
    rgb8(222, 96, 77),   rgb8(213, 80, 66),   rgb8(203, 62, 56),   rgb8(192, 40, 47),
    rgb8(180, 4, 38),
}};

}  // namespace frazil::render::tables
