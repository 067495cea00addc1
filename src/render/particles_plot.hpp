#pragma once
// Particles and the contact-force network, drawn to scale in a data frame (Maréchal et al. 2014,
// Figure 4: the network of contact forces between particles piled against the filter).
//
// Particles are disks of their true radius (data units), plain or coloured through a colour map
// by one quantity per particle. The network is one segment per contact, between the two centres
// (or from a centre to a wall contact point), with line width proportional to the normal force:
//   width = max_width_pt * F / F_scale,   F_scale = the largest force unless given,
// so the strongest force chains read at once; a legend shows widths for reference forces.

#include <array>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "render/axes.hpp"
#include "render/canvas.hpp"
#include "render/colormap.hpp"
#include "render/legend.hpp"

namespace frazil::render {

struct ParticleSet {
  std::vector<std::array<double, 2>> centre;  // m
  std::vector<double> radius;                 // m
  std::vector<double> value;                  // one per particle to colour by, or empty = plain
  std::size_t size() const { return centre.size(); }
  // Throws InputError on mismatched sizes or a negative/non-finite radius.
  void validate() const;
};

struct ParticleStyle {
  Rgb fill{0.80, 0.88, 0.97};  // plain particles: pale ice blue
  Rgb edge{0.25, 0.30, 0.40};
  double edge_width_pt = 0.3;  // 0 = no outline
  double alpha = 1.0;          // fill opacity (e.g. 0.5 over a field)
  // Colouring by value (used when ParticleSet::value is not empty).
  std::string quantity;
  std::string unit;
  std::string colormap = "viridis";
  std::optional<double> vmin;
  std::optional<double> vmax;
};

struct ForceNetwork {
  std::vector<std::array<double, 2>> a;  // segment ends, m
  std::vector<std::array<double, 2>> b;
  std::vector<double> force;  // N (per unit depth in 2D), >= 0
  std::size_t size() const { return force.size(); }
  // Throws InputError on mismatched sizes or a negative/non-finite force.
  void validate() const;
};

struct NetworkStyle {
  double max_width_pt = 3.0;          // width of the segment carrying F_scale, (0, 50]
  std::optional<double> force_scale;  // N; default: the largest force in the network
  double min_fraction = 0.0;          // segments with F < min_fraction * F_scale are not drawn
  Rgb colour{0.75, 0.10, 0.10};
  std::string unit = "N";
};

// The colour range for coloured particles (data range of the values unless vmin/vmax are set).
ColorRange particle_range(const ParticleSet& particles, const ParticleStyle& style);
void draw_particles(Canvas& canvas, const Axes& axes, const ParticleSet& particles,
                    const ParticleStyle& style, const ColorMap& map, const ColorRange& range);

// F_scale for a network (style.force_scale or the largest force; 1 if all forces are 0).
double network_force_scale(const ForceNetwork& network, const NetworkStyle& style);
// Segment width in pixels for force f.
double segment_width_px(const Canvas& canvas, double f, double f_scale, const NetworkStyle& style);
void draw_force_network(Canvas& canvas, const Axes& axes, const ForceNetwork& network,
                        const NetworkStyle& style, double f_scale);
// Legend entries for 2-3 round reference forces up to F_scale, drawn at their widths.
std::vector<LegendEntry> force_legend(double f_scale, const NetworkStyle& style);

}  // namespace frazil::render
