#pragma once
// A synthetic stand-in for the paper's 2D filter case (Maréchal et al. 2014, §4: a 10 cm by
// 2.5 cm pipe segment, ideal filter at mid-length, inlet velocity 0.1 m/s, particle diameters
// 150-250 µm), made of analytic fields, not a simulation: a deposit grows upstream of the
// filter, thicker at the bottom; the solid fraction is ~0.6 inside it; the velocity is a
// Poiseuille profile slowed in the deposit and sped up beside it; contact forces grow towards
// the filter (the drag of the stack upstream). Used to exercise every figure.

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "png_probe.hpp"
#include "render/figure_data.hpp"

namespace frazil::render::testing {

struct SyntheticCase {
  double length = 0.10;
  double height = 0.025;
  double filter_x = 0.05;
  double u_in = 0.1;
  // Deposit thickness (m) at height y and time t: grows ~ t, thicker at the bottom.
  double deposit(double y, double t) const { return 0.0016 * t * (1.0 - 0.55 * y / height); }
  double solid_fraction(double x, double y, double t) const {
    const double d = deposit(y, t);
    const double s = (filter_x - x) / std::max(d, 1e-9);  // 0 at the filter, 1 at the deposit front
    if (x > filter_x || s > 1.0) {
      // Dilute suspension upstream, clear downstream.
      return x < filter_x ? 0.01 * std::exp(-(filter_x - x) / 0.03) : 0.0;
    }
    return 0.6 - 0.1 * s;
  }
  double velocity(double x, double y, double t) const {
    const double eta = y / height;
    const double u = 6.0 * u_in * eta * (1.0 - eta);  // Poiseuille, mean u_in
    const double a = solid_fraction(x, y, t);
    // Slower in the deposit, faster above it near the filter (flow goes round the thick part).
    const double near = std::exp(-std::pow((x - filter_x) / 0.008, 2));
    return u * (1.0 - 1.4 * a) * (1.0 + 0.5 * near * eta * t / 3.0);
  }

  Snapshot snapshot(double t, int nx, int ny, unsigned seed = 7) const {
    Snapshot s;
    s.time = t;
    s.mesh = triangle_mesh(length, height, nx, ny);
    CellField alpha{"solid_fraction", "-", {}};
    CellField speed{"velocity_magnitude", "m/s", {}};
    for (const auto& c : centroids(s.mesh)) {
      alpha.values.push_back(solid_fraction(c[0], c[1], t));
      speed.values.push_back(velocity(c[0], c[1], t));
    }
    s.fields = {alpha, speed};
    // Particles on a jittered hexagonal lattice filling the deposit.
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> radius(75e-6, 125e-6);
    std::uniform_real_distribution<double> jitter(-10e-6, 10e-6);
    const double pitch = 230e-6;
    const double row_h = pitch * std::sqrt(3.0) / 2.0;
    std::vector<std::pair<int, int>> lattice;
    for (int j = 0; (j + 0.5) * row_h < height; ++j) {
      const double y = (j + 0.5) * row_h;
      const double d = deposit(y, t);
      for (int i = 0; (i + 0.5) * pitch < d; ++i) {
        const double x = filter_x - (i + 0.5 + 0.5 * (j % 2)) * pitch;
        if (filter_x - x > d) break;
        s.particles.centre.push_back({x + jitter(rng), y + jitter(rng)});
        s.particles.radius.push_back(radius(rng));
        lattice.emplace_back(i, j);
      }
    }
    // Contacts between lattice neighbours; force ~ the drag of the stack upstream (the particle's
    // depth in the deposit from its front), times a random factor for the irregular stack.
    std::uniform_real_distribution<double> factor(0.2, 1.0);
    const auto n = s.particles.size();
    for (std::size_t p = 0; p < n; ++p) {
      for (std::size_t q = p + 1; q < n; ++q) {
        const double dx = s.particles.centre[q][0] - s.particles.centre[p][0];
        const double dy = s.particles.centre[q][1] - s.particles.centre[p][1];
        if (std::abs(dx) > 1.3 * pitch || std::abs(dy) > 1.3 * pitch) continue;
        if (dx * dx + dy * dy > 1.2 * pitch * pitch) continue;
        const double y = s.particles.centre[p][1];
        const double depth = deposit(y, t) - (filter_x - s.particles.centre[p][0]);
        s.contacts.a.push_back(s.particles.centre[p]);
        s.contacts.b.push_back(s.particles.centre[q]);
        s.contacts.force.push_back(2e-6 * std::max(depth, 0.0) / pitch * factor(rng));
      }
      // Filter contact of the particles touching it.
      if (filter_x - s.particles.centre[p][0] < 0.8 * pitch) {
        const double y = s.particles.centre[p][1];
        s.contacts.a.push_back(s.particles.centre[p]);
        s.contacts.b.push_back({filter_x, y});
        s.contacts.force.push_back(2e-6 * deposit(y, t) / pitch * factor(rng));
      }
    }
    return s;
  }

  // series.csv text: one row per step of dt up to t_end.
  std::string series_csv(double t_end, double dt) const {
    std::string text =
        "time,pressure_drop,flow_rate,injected,in_domain,captured,escaped,max_overlap,"
        "contact_iterations\n";
    char row[256];
    for (int k = 0; k * dt <= t_end + 1e-12; ++k) {
      const double t = k * dt;
      const double injected = std::min(1000.0, std::floor(400.0 * t));
      const double captured = std::floor(std::max(0.0, injected - 120.0 * (1.0 - std::exp(-t))));
      const double dp = 0.08 + 2.5 * t * t;  // Pa: grows as the deposit's resistance grows
      const double q = u_in * height * (1.0 - 0.15 * t / 3.0);  // m^3/s per unit depth
      std::snprintf(row, sizeof row, "%.6g,%.6g,%.6g,%.0f,%.0f,%.0f,0,%.3g,%d\n", t, dp, q,
                    injected, injected - captured, captured, 1e-7 * t, 20 + k % 7);
      text += row;
    }
    return text;
  }
};

}  // namespace frazil::render::testing
