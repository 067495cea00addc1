#include "app/runners/snapshot_output.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <vector>

#include <fmt/format.h>

#include "io/vtk_polydata.hpp"
#include "io/vtk_unstructured.hpp"
#include "render/figure_data.hpp"

namespace frazil::app {

namespace fs = std::filesystem;

SnapshotOutput::SnapshotOutput(const fs::path& results)
    : results_(results),
      fields_(results / "fields.pvd"),
      particles_(results / "particles.pvd"),
      contacts_(results / "contacts.pvd") {
  for (const char* dir : {"fields", "particles", "contacts", "figures/data"})
    fs::create_directories(results / dir);
}

SnapshotOutput::SnapshotOutput(const fs::path& results, const Collections& resumed)
    : SnapshotOutput(results) {
  const auto resume = [&](io::PvdCollection& pvd, const std::vector<io::PvdCollection::Entry>& e) {
    std::error_code ignored;
    fs::remove(pvd.path(), ignored);
    for (const io::PvdCollection::Entry& entry : e) pvd.add(entry.time, entry.file, entry.part);
  };
  resume(fields_, resumed.fields);
  resume(particles_, resumed.particles);
  resume(contacts_, resumed.contacts);
  count_ = static_cast<int>(resumed.fields.size());
}

SnapshotOutput::Collections SnapshotOutput::collections() const {
  return {fields_.entries(), particles_.entries(), contacts_.entries()};
}

void SnapshotOutput::write_vtk(const coupling::FilterSnapshot& s) {
  const std::string stem = fmt::format("{:05d}", count_++);

  std::vector<Vec3> velocity(static_cast<std::size_t>(s.velocity->size()));
  for (Index c = 0; c < s.velocity->size(); ++c) velocity[c] = s.velocity->at(c);
  io::FieldSet cells;
  cells.vectors.push_back({"velocity", velocity});
  cells.scalars.push_back({"pressure", s.pressure});
  cells.scalars.push_back({"solid_fraction", s.solid_fraction});
  cells.scalars.push_back({"viscosity", s.viscosity});
  const fs::path field_file = fs::path("fields") / ("fields_" + stem + ".vtu");
  io::write_vtu(results_ / field_file, *s.mesh, cells);
  fields_.add(s.time, field_file);

  // 1 (captured) for the particles the deposit holds, when the snapshot says which.
  std::vector<std::int32_t> state(s.particle_state.size());
  for (std::size_t p = 0; p < state.size(); ++p) {
    const bool held = p < s.particle_in_deposit.size() && s.particle_in_deposit[p] != 0;
    state[p] = held ? 1 : static_cast<std::int32_t>(s.particle_state[p]);
  }
  std::vector<Real> force_magnitude(s.particle_contact_force.size());
  for (std::size_t p = 0; p < force_magnitude.size(); ++p)
    force_magnitude[p] = s.particle_contact_force[p].norm();
  io::FieldSet points;
  points.scalars.push_back({"radius", s.particle_radius});
  points.vectors.push_back({"velocity", s.particle_velocity});
  // The coupling may not report per-particle contact forces; write the array only when it does.
  if (force_magnitude.size() == s.particle_radius.size())
    points.scalars.push_back({"contact_force", force_magnitude});
  points.ints.push_back({"state", state});
  const fs::path particle_file = fs::path("particles") / ("particles_" + stem + ".vtp");
  io::write_vtp_points(results_ / particle_file, s.particle_position, points);
  particles_.add(s.time, particle_file);

  const auto& net = *s.contacts;
  std::vector<Vec3> ends;
  std::vector<Index> endpoints;
  for (Index c = 0; c < net.size(); ++c) {
    ends.push_back(net.point_a[c]);
    ends.push_back(net.point_b[c]);
    endpoints.push_back(2 * c);
    endpoints.push_back(2 * c + 1);
  }
  io::FieldSet lines;
  lines.scalars.push_back({"force", net.force});
  const fs::path contact_file = fs::path("contacts") / ("contacts_" + stem + ".vtp");
  io::write_vtp_lines(results_ / contact_file, ends, endpoints, lines);
  contacts_.add(s.time, contact_file);
}

void SnapshotOutput::write_figure_data(const coupling::FilterSnapshot& s) {
  render::Snapshot out;
  out.time = s.time;
  const mesh::Mesh& m = *s.mesh;
  std::vector<std::array<double, 2>> corners;
  for (Index c = 0; c < m.n_cells(); ++c) {
    corners.clear();
    for (Index p : m.cell_points(c)) corners.push_back({m.points()[p].x(), m.points()[p].y()});
    out.mesh.add_polygon(corners);
  }
  render::CellField alpha{"solid_fraction", "-", {}};
  render::CellField speed{"velocity_magnitude", "m/s", {}};
  for (Index c = 0; c < m.n_cells(); ++c) {
    alpha.values.push_back(s.solid_fraction[c]);
    speed.values.push_back(s.velocity->at(c).norm());
  }
  out.fields = {alpha, speed};
  for (std::size_t p = 0; p < s.particle_radius.size(); ++p) {
    out.particles.centre.push_back({s.particle_position[p].x(), s.particle_position[p].y()});
    out.particles.radius.push_back(s.particle_radius[p]);
  }
  const auto& net = *s.contacts;
  for (Index c = 0; c < net.size(); ++c) {
    out.contacts.a.push_back({net.point_a[c].x(), net.point_a[c].y()});
    out.contacts.b.push_back({net.point_b[c].x(), net.point_b[c].y()});
    out.contacts.force.push_back(net.force[c]);
  }
  // lambda_c is the force between the spheres the particles stand for (method.md §4.2), also in
  // 2D: N, not per unit depth (only the filter-force monitor is scaled by 3/(4r)).
  out.force_unit = std::string("N");  // = "N" trips a GCC 12 -O3 false -Wrestrict
  render::write_snapshot(results_ / "figures" / "data" / render::snapshot_file_name(s.time), out);
}

bool is_figure_time(const RunSettings& run, Real t, Real dt) {
  return std::any_of(run.output.figure_times.begin(), run.output.figure_times.end(),
                     [&](Real f) { return std::abs(f - t) <= 0.5 * dt; });
}

void drop_figures_after(const fs::path& results, const RunSettings& run, Real t, Real dt) {
  const fs::path figures = results / "figures";
  std::vector<std::string> dropped_tags;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(figures / "data", ec)) {
    const std::string name = e.path().filename().string();
    if (!name.starts_with("snapshot_") || !name.ends_with(".txt")) continue;
    const Real time = std::strtod(name.c_str() + std::string_view("snapshot_").size(), nullptr);
    if (time > t + 0.5 * dt || (std::abs(time - t) <= 0.5 * dt && !is_figure_time(run, t, dt))) {
      std::error_code ignored;
      fs::remove(e.path(), ignored);
      dropped_tags.push_back(fmt::format("_t{:.3f}.", time));
    }
  }
  for (const auto& e : fs::directory_iterator(figures, ec)) {
    const std::string name = e.path().filename().string();
    for (const std::string& tag : dropped_tags) {
      if (e.is_regular_file() && name.find(tag) != std::string::npos) {
        std::error_code ignored;
        fs::remove(e.path(), ignored);
      }
    }
  }
}

}  // namespace frazil::app
