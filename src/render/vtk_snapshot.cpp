// Figure snapshots from a run's VTK files (see vtk_snapshot.hpp).

#include "render/vtk_snapshot.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.hpp"

namespace frazil::render {

namespace {

bool is_3d_cell_type(int type) {
  return type == 10 || type == 12 || type == 13 || type == 14 || type == 42;
}

// Particle centres and radii in 3D, for the contacts' distance test.
double largest_radius(const io::VtkDataSet* particles) {
  if (!particles) return 0.0;
  const io::VtkArray* r = particles->find_point_array("radius");
  if (!r || r->values.empty()) return 0.0;
  return *std::max_element(r->values.begin(), r->values.end());
}

void add_fields(const io::VtkDataSet& grid, const std::vector<Index>* cells, Snapshot& s) {
  const auto pick = [&](const std::vector<double>& values, int components, int k) {
    std::vector<double> out;
    const std::size_t n = cells ? cells->size() : values.size() / components;
    out.reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t c = cells ? static_cast<std::size_t>((*cells)[i]) : i;
      out.push_back(values[c * components + k]);
    }
    return out;
  };
  for (const io::VtkArray& a : grid.cell_data) {
    if (a.components == 1) {
      s.fields.push_back({a.name, field_unit(a.name), pick(a.values, 1, 0)});
    } else if (a.name == "velocity" && a.components == 3) {
      const std::vector<double> ux = pick(a.values, 3, 0), uy = pick(a.values, 3, 1),
                                uz = pick(a.values, 3, 2);
      std::vector<double> mag(ux.size());
      for (std::size_t i = 0; i < mag.size(); ++i) {
        mag[i] = std::sqrt(ux[i] * ux[i] + uy[i] * uy[i] + uz[i] * uz[i]);
      }
      s.fields.push_back({"velocity_magnitude", "m/s", std::move(mag)});
    }
  }
}

}  // namespace

bool is_3d_grid(const io::VtkDataSet& grid) {
  return std::any_of(grid.cells.types.begin(), grid.cells.types.end(), is_3d_cell_type);
}

CutPlane mid_plane(const io::VtkDataSet& grid) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  Vec3 lo(kInf, kInf, kInf), hi(-kInf, -kInf, -kInf);
  for (const Vec3& p : grid.points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  if (grid.points.empty()) lo = hi = Vec3::Zero();
  const Vec3 extent = hi - lo;
  // The main axis: the direction of the mean flow when the grid has a velocity, else the
  // longest side of the box.
  int main = 0;
  extent.maxCoeff(&main);
  if (const io::VtkArray* u = grid.find_cell_array("velocity"); u && u->components == 3) {
    Vec3 sum = Vec3::Zero();
    for (std::size_t c = 0; c < u->n_tuples(); ++c) {
      sum += Vec3(u->values[3 * c], u->values[3 * c + 1], u->values[3 * c + 2]);
    }
    if (sum.norm() > 0.0) sum.cwiseAbs().maxCoeff(&main);
  }
  // The normal: the shorter of the two other sides, the later axis when they are within 1 %
  // (a tie: a meshed pipe along x is seen in x, y).
  const int a = (main + 1) % 3, b = (main + 2) % 3;
  int normal = extent[a] < extent[b] ? a : b;
  if (std::abs(extent[a] - extent[b]) <= 0.01 * std::max(extent[a], extent[b])) {
    normal = std::max(a, b);
  }
  // The centre, with round-off about 0 (a mesh symmetric about an axis) written as 0.
  Vec3 centre = 0.5 * (lo + hi);
  for (int k = 0; k < 3; ++k) {
    if (std::abs(centre[k]) < 1e-9 * extent.maxCoeff()) centre[k] = 0.0;
  }
  return CutPlane::normal_to_axis(normal, centre, main);
}

std::string field_unit(std::string_view name) {
  if (name == "solid_fraction") return "-";
  if (name == "velocity_magnitude" || name == "velocity") return "m/s";
  if (name == "pressure") return "Pa";
  if (name == "viscosity") return "Pa·s";
  return "";
}

Snapshot snapshot_from_vtk(const VtkSnapshotSources& src, const std::optional<CutPlane>& given) {
  Snapshot s;
  s.time = src.time;
  s.mesh.offsets = {0};
  bool three_d = false;
  CutPlane plane;
  if (src.fields) {
    three_d = is_3d_grid(*src.fields);
    if (three_d) {
      plane = given ? *given : mid_plane(*src.fields);
      const PlaneCut cut = cut_cells(src.fields->points, src.fields->cells.connectivity,
                                     src.fields->cells.offsets, plane);
      s.mesh = cut.polygons;
      add_fields(*src.fields, &cut.cell, s);
    } else {
      std::vector<std::array<double, 2>> corners;
      for (std::size_t c = 0; c < src.fields->cells.size(); ++c) {
        corners.clear();
        for (const std::int64_t p : src.fields->cells.points_of(c)) {
          const Vec3& x = src.fields->points[static_cast<std::size_t>(p)];
          corners.push_back({x.x(), x.y()});
        }
        s.mesh.add_polygon(corners);
      }
      add_fields(*src.fields, nullptr, s);
    }
  } else if (given) {
    three_d = true;
    plane = *given;
  }
  if (three_d) {
    s.x_label = plane.u_label;
    s.y_label = plane.v_label;
  }
  if (src.particles && !src.particles->points.empty()) {
    const io::VtkArray* r = src.particles->find_point_array("radius");
    if (!r) throw InputError("particles file has no 'radius' array");
    for (std::size_t i = 0; i < src.particles->points.size(); ++i) {
      const Vec3& x = src.particles->points[i];
      double radius = r->values[i];
      if (three_d) {
        const double d = plane.distance(x);
        if (std::abs(d) >= radius) continue;
        radius = std::sqrt(radius * radius - d * d);
        s.particles.centre.push_back(plane.project(x));
      } else {
        s.particles.centre.push_back({x.x(), x.y()});
      }
      s.particles.radius.push_back(radius);
    }
  }
  if (src.contacts && !src.contacts->lines.connectivity.empty()) {
    const io::VtkArray* f = src.contacts->find_cell_array("force");
    if (!f) throw InputError("contacts file has no 'force' array");
    const double reach = largest_radius(src.particles);
    const std::size_t first_line = src.contacts->verts.size();  // cell data: verts, then lines
    for (std::size_t k = 0; k < src.contacts->lines.size(); ++k) {
      const std::vector<std::int64_t> ends = src.contacts->lines.points_of(k);
      if (ends.size() != 2) continue;
      const Vec3& a = src.contacts->points[static_cast<std::size_t>(ends[0])];
      const Vec3& b = src.contacts->points[static_cast<std::size_t>(ends[1])];
      if (three_d) {
        if (std::abs(plane.distance(a)) > reach || std::abs(plane.distance(b)) > reach) continue;
        s.contacts.a.push_back(plane.project(a));
        s.contacts.b.push_back(plane.project(b));
      } else {
        s.contacts.a.push_back({a.x(), a.y()});
        s.contacts.b.push_back({b.x(), b.y()});
      }
      s.contacts.force.push_back(f->values[first_line + k]);
    }
  }
  return s;
}

}  // namespace frazil::render
