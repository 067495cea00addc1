// The fluid-only case kinds, each a set-up for run_fluid_case (fluid_case.hpp): mesh from
// [mesh], FluidParams from [fluid], the kind's fixed patches and boundary values from
// [boundary], and its exact or reference solution.
//
//   cavity     lid-driven cavity (references.md §1): channel mesh length x height, lid = patch
//              top moving at boundary.lid_speed, other sides no-slip. On the unit square with
//              lid speed 1 and Re = rho U L / mu = 100 or 1000, the centreline velocities are
//              compared with Ghia, Ghia & Shin (1982) (max |u - u_Ghia| on x = 0.5, max
//              |v - v_Ghia| on y = 0.5; cubic interpolation of the cell columns next to the line).
//   channel    2D (mesh.nz = 0): plane channel, velocity inlet (boundary.inlet_profile,
//              inlet_mean_speed), pressure outlet, no-slip bottom/top. With the parabolic
//              profile the exact solution is plane Poiseuille flow (references.md §4):
//              u = 6 U y (H - y) / H^2, p = p_out + 12 mu U (L - x) / H^2.
//              3D (mesh.nz > 0): box [0, L] x [0, H] x [0, W], patches inlet, outlet, walls
//              (the duct of references.md §4; no exact solution is compared).
//   kovasznay  Kovasznay flow (references.md §2) on [-0.5, -0.5] + [0, L] x [0, H] (the mesh
//              starts at the origin; the exact solution is evaluated at x - (0.5, 0.5)),
//              Re = rho / mu (U = 1, length 1), exact velocity on all sides, pressure compared
//              after removing the mean.
#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "app/reference/ghia_tables.hpp"
#include "app/runners/fluid_case.hpp"

namespace frazil::app {

namespace {

mesh::Mesh channel_mesh(const config::ResolvedConfig& cfg) {
  mesh::ChannelSpec spec;
  spec.length = cfg.get_real("mesh.length");
  spec.height = cfg.get_real("mesh.height");
  spec.nx = static_cast<Index>(cfg.get_int("mesh.nx"));
  spec.ny = static_cast<Index>(cfg.get_int("mesh.ny"));
  return mesh::make_channel_2d(spec);
}

Real cubic_at(const std::vector<Real>& x, const std::vector<Real>& y, Real t) {
  const auto n = static_cast<long>(x.size());
  long k = std::upper_bound(x.begin(), x.end(), t) - x.begin() - 2;
  k = std::clamp(k, 0L, n - 4);
  Real s = 0.0;
  for (long i = k; i < k + 4; ++i) {
    Real l = 1.0;
    for (long j = k; j < k + 4; ++j)
      if (j != i) l *= (t - x[j]) / (x[i] - x[j]);
    s += l * y[i];
  }
  return s;
}

// Centreline profile of velocity component `comp` along the line `line_axis` = 0.5 (cells
// whose centroids straddle it, weighted by distance), as (coordinate, value) with the wall
// values at both ends.
void centreline(const fluid::FluidSolver& f, int comp, int line_axis, Real wall_at_one,
                std::vector<Real>& coord, std::vector<Real>& value) {
  const mesh::Mesh& m = f.mesh();
  const int along = 1 - line_axis;
  Real h = 1.0;  // smallest cell size across the line
  for (Index c = 0; c < m.n_cells(); ++c) h = std::min(h, std::sqrt(m.cell_volume(c)));
  std::vector<std::pair<Real, Real>> pts{{0.0, 0.0}, {1.0, wall_at_one}};
  std::vector<std::pair<Real, std::pair<Real, Real>>> acc;  // coordinate -> (sum, weight)
  for (Index c = 0; c < m.n_cells(); ++c) {
    const Vec3& x = m.cell_centroid(c);
    const Real d = std::abs(x[line_axis] - 0.5);
    if (d >= h) continue;
    const Real w = h - d;
    auto it = std::find_if(acc.begin(), acc.end(),
                           [&](const auto& a) { return std::abs(a.first - x[along]) < 1e-9; });
    if (it == acc.end()) it = acc.insert(acc.end(), {x[along], {0.0, 0.0}});
    it->second.first += w * f.velocity()[comp][c];
    it->second.second += w;
  }
  for (const auto& [x, sw] : acc) pts.emplace_back(x, sw.first / sw.second);
  std::sort(pts.begin(), pts.end());
  coord.clear();
  value.clear();
  for (const auto& [a, b] : pts) coord.push_back(a), value.push_back(b);
}

std::string ghia_report(const fluid::FluidSolver& f, Real re) {
  const bool high = re > 500;
  std::vector<Real> xu, yu, xv, yv;
  centreline(f, 0, 0, 1.0, xu, yu);  // u(0.5, y), lid u = 1 at y = 1
  centreline(f, 1, 1, 0.0, xv, yv);  // v(x, 0.5)
  Real du = 0, dv = 0;
  for (const auto& g : reference::kGhiaU)
    du = std::max(du, std::abs(cubic_at(xu, yu, g.coord) - (high ? g.re1000 : g.re100)));
  for (const auto& g : reference::kGhiaV)
    dv = std::max(dv, std::abs(cubic_at(xv, yv, g.coord) - (high ? g.re1000 : g.re100)));
  return fmt::format(
      "cavity Re = {:g} against Ghia et al. (1982): max |u - u_Ghia| = {:.4f} on x = 0.5, "
      "max |v - v_Ghia| = {:.4f} on y = 0.5",
      re, du, dv);
}

}  // namespace

void run_cavity(RunContext& context) {
  const auto& cfg = context.config;
  FluidCaseSetup s;
  s.kind = "cavity";
  s.mesh = channel_mesh(cfg);
  s.params = read_fluid_params(cfg);
  const Real lid = cfg.get_real("boundary.lid_speed");
  s.boundary = [lid](const mesh::Mesh& m) {
    fluid::BoundaryConditions b(m);
    for (const char* wall : {"inlet", "outlet", "bottom"})
      b.set(wall, fluid::PatchBc::no_slip_wall());
    b.set("top", fluid::PatchBc::moving_wall(Vec3(lid, 0, 0)));
    return b;
  };
  const Real length = cfg.get_real("mesh.length"), height = cfg.get_real("mesh.height");
  const Real re = s.params.density * lid * length / s.params.viscosity;
  const bool unit =
      std::abs(length - 1) < 1e-12 && std::abs(height - 1) < 1e-12 && std::abs(lid - 1) < 1e-12;
  if (unit && (std::abs(re - 100) < 1e-9 * 100 || std::abs(re - 1000) < 1e-9 * 1000))
    s.reference_report = [re](const fluid::FluidSolver& f) { return ghia_report(f, re); };
  else
    s.reference_report = [re](const fluid::FluidSolver&) {
      return fmt::format(
          "cavity Re = {:g}: Ghia et al.'s tables need the unit square, lid speed 1 and Re = 100 "
          "or 1000; no comparison",
          re);
    };
  run_fluid_case(context, std::move(s));
}

void run_channel(RunContext& context) {
  const auto& cfg = context.config;
  FluidCaseSetup s;
  s.kind = "channel";
  s.params = read_fluid_params(cfg);
  s.inlet = "inlet";
  s.outlet = "outlet";
  const Real length = cfg.get_real("mesh.length"), height = cfg.get_real("mesh.height");
  const Index nz = static_cast<Index>(cfg.get_int("mesh.nz"));
  if (nz > 0) {
    mesh::BoxSpec box{Vec3(0, 0, 0), Vec3(length, height, cfg.get_real("mesh.width")),
                      static_cast<Index>(cfg.get_int("mesh.nx")),
                      static_cast<Index>(cfg.get_int("mesh.ny")), nz};
    s.mesh = mesh::make_box_3d(box);
  } else {
    s.mesh = channel_mesh(cfg);
  }
  const Real mean = cfg.get_real("boundary.inlet_mean_speed");
  const Real p_out = cfg.get_real("boundary.outlet_pressure");
  const bool parabolic = cfg.get_string("boundary.inlet_profile") == "parabolic";
  s.boundary = [=](const mesh::Mesh& m) {
    fluid::BoundaryConditions b(m);
    b.set("inlet", parabolic ? fluid::parabolic_inlet(m, "inlet", mean)
                             : fluid::PatchBc::uniform_inlet(Vec3(mean, 0, 0)));
    b.set("outlet", fluid::PatchBc::pressure_outlet(p_out));
    for (const auto& patch : m.patches())
      if (patch.name != "inlet" && patch.name != "outlet")
        b.set(patch.name, fluid::PatchBc::no_slip_wall());
    return b;
  };
  s.initial_velocity = [mean](const Vec3&) { return Vec3(mean, 0, 0); };
  if (nz == 0 && parabolic) {
    const Real mu = s.params.viscosity;
    s.exact_velocity = [=](const Vec3& x) {
      return Vec3(6 * mean * x.y() * (height - x.y()) / (height * height), 0, 0);
    };
    s.exact_pressure = [=](const Vec3& x) {
      return p_out + 12 * mu * mean * (length - x.x()) / (height * height);
    };
  }
  run_fluid_case(context, std::move(s));
}

void run_kovasznay(RunContext& context) {
  const auto& cfg = context.config;
  FluidCaseSetup s;
  s.kind = "kovasznay";
  s.mesh = channel_mesh(cfg);
  s.params = read_fluid_params(cfg);
  const Real re = s.params.density / s.params.viscosity;
  const Real pi = std::numbers::pi;
  const Real lam = re / 2 - std::sqrt(re * re / 4 + 4 * pi * pi);
  const Vec3 shift(-0.5, -0.5, 0.0);
  const fluid::VectorFunction exact_u = [=](const Vec3& xm) {
    const Vec3 x = xm + shift;
    return Vec3(1.0 - std::exp(lam * x.x()) * std::cos(2 * pi * x.y()),
                lam / (2 * pi) * std::exp(lam * x.x()) * std::sin(2 * pi * x.y()), 0.0);
  };
  s.exact_velocity = exact_u;
  const Real rho = s.params.density;  // p = rho (1 - e^(2 l x)) / 2 (kinematic form times rho)
  s.exact_pressure = [=](const Vec3& xm) {
    return rho * 0.5 * (1.0 - std::exp(2.0 * lam * (xm.x() + shift.x())));
  };
  s.pressure_up_to_constant = true;
  s.boundary = [exact_u](const mesh::Mesh& m) {
    fluid::BoundaryConditions b(m);
    const auto bc =
        fluid::PatchBc::velocity_inlet([exact_u](const Vec3& x, Real) { return exact_u(x); });
    for (const auto& patch : m.patches()) b.set(patch.name, bc);
    return b;
  };
  run_fluid_case(context, std::move(s));
}

}  // namespace frazil::app
