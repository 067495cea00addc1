#include "app/setup/fluid_setup.hpp"

#include <fmt/format.h>

#include "app/monitors/monitor_factory.hpp"
#include "app/setup/boundary_setup.hpp"
#include "app/setup/case_expressions.hpp"
#include "app/setup/collect_problems.hpp"
#include "app/setup/mesh_setup.hpp"
#include "core/config_reader.hpp"
#include "fluid/zone_upstream_side.hpp"
#include "linalg/linear_solver.hpp"
#include "mesh/baffle.hpp"
#include "mesh/connectivity.hpp"
#include "mesh/describe.hpp"

namespace frazil::app {

fluid::FluidParams read_fluid_params(const config::ResolvedConfig& cfg) {
  fluid::FluidParams p;
  apply_fluid_keys(cfg, p);
  return p;
}

void apply_fluid_keys(const config::ResolvedConfig& cfg, fluid::FluidParams& p) {
  p.density = cfg.get_real("fluid.density");
  p.viscosity = cfg.get_real("fluid.viscosity");
  p.algorithm = cfg.get_string("fluid.algorithm");
  p.time_scheme = cfg.get_string("fluid.time_scheme");
  p.order = static_cast<int>(cfg.get_int("fluid.order"));
  p.max_outer_iterations = static_cast<int>(cfg.get_int("fluid.max_outer_iterations"));
  p.outer_tolerance = cfg.get_real("fluid.outer_tolerance");
  p.divergence_speed_factor = cfg.get_real("fluid.divergence_speed_factor");
  p.relax_velocity = cfg.get_real("fluid.relax_velocity");
  p.relax_pressure = cfg.get_real("fluid.relax_pressure");
  p.non_orthogonal_correctors = static_cast<int>(cfg.get_int("fluid.non_orthogonal_correctors"));
  p.pressure_solver.method = cfg.get_string("fluid.pressure_solver");
  if (!linalg::linear_solver_available(p.pressure_solver.method))
    throw cfg.error_at("fluid.pressure_solver",
                       fmt::format("\"{}\" is not available in this build (frazil was built "
                                   "without PETSc); use \"cg_ic\"",
                                   p.pressure_solver.method));
  p.pressure_solver.preconditioner_lifetime =
      static_cast<int>(cfg.get_int("fluid.pressure_preconditioner_reuse"));
  if (p.pressure_solver.method != "cg_amg" &&
      cfg.entry("fluid.pressure_preconditioner_reuse").origin != config::Origin::default_value)
    throw cfg.error_at("fluid.pressure_preconditioner_reuse",
                       "is used only with fluid.pressure_solver = \"cg_amg\"");
}

namespace {

// The steady / transient keys: a steady run reads no [time] and no transient solver key.
void read_time_keys(const config::ResolvedConfig& cfg, FluidSetup& s) {
  s.steady = cfg.get_bool("fluid.steady");
  if (s.steady) {
    s.params.max_steady_iterations = static_cast<int>(cfg.get_int("fluid.max_steady_iterations"));
    return;
  }
  s.time = read_time_settings(cfg);
}

// `unplaced`: the mesh file's groups that made no zone (the message then says why).
const mesh::FaceZone& find_zone(const config::ResolvedTable& t, const mesh::Mesh& mesh,
                                const std::string& name, std::string_view key = {},
                                const std::vector<mesh_gmsh::UnplacedGroup>& unplaced = {}) {
  const auto found = std::find_if(mesh.face_zones().begin(), mesh.face_zones().end(),
                                  [&](const mesh::FaceZone& z) { return z.name == name; });
  if (found != mesh.face_zones().end()) return *found;
  std::vector<std::string> names;
  for (const mesh::FaceZone& z : mesh.face_zones()) names.push_back(z.name);
  const std::string message = fmt::format(
      "the mesh has no face zone '{}'{} (zones: {})", name, unplaced_group_note(unplaced, name),
      names.empty() ? std::string("none") : fmt::format("{}", fmt::join(names, ", ")));
  throw key.empty() ? t.error(message) : t.error_at(key, message);
}

struct JumpZones {
  std::vector<PorousZone> porous;
  std::vector<std::unique_ptr<fluid::Valve>> valves;
};

// A valve table, once every porous jump zone's faces are known (they orient its faces).
std::unique_ptr<fluid::Valve> read_valve(const config::ResolvedTable& t, const mesh::Mesh& mesh,
                                         const fluid::FluidParams& params,
                                         const std::vector<Index>& jump_faces,
                                         const std::vector<std::string>& jump_zones) {
  fluid::ValveParams v;
  v.cracking_pressure = t.get_real("cracking_pressure");
  v.reseat_pressure =
      t.has("reseat_pressure") ? t.get_real("reseat_pressure") : v.cracking_pressure;
  v.loss_coefficient = t.get_real("loss_coefficient");
  v.characteristic = t.get_string("characteristic") == "relief"
                         ? fluid::ValveCharacteristic::relief
                         : fluid::ValveCharacteristic::orifice;
  if (v.reseat_pressure > v.cracking_pressure)
    throw t.error_at("reseat_pressure",
                     fmt::format("{} Pa is above cracking_pressure = {} Pa (a valve re-seats at "
                                 "or below the pressure that opens it)",
                                 v.reseat_pressure, v.cracking_pressure));
  const std::string& patch_name = t.get_string("upstream_patch");
  const mesh::Patch* patch = mesh.find_patch(patch_name);
  if (patch == nullptr) {
    std::vector<std::string> names;
    for (const mesh::Patch& p : mesh.patches()) names.push_back(p.name);
    throw t.error_at("upstream_patch", fmt::format("the mesh has no patch '{}' (patches: {})",
                                                   patch_name, fmt::join(names, ", ")));
  }
  auto oriented = [&](const std::string& name, std::string_view key) {
    fluid::OrientedZone z{name, find_zone(t, mesh, name, key).faces, {}};
    try {
      z.upstream_sign = fluid::upstream_signs(mesh, jump_faces, *patch, z.faces);
    } catch (const InputError& e) {
      throw t.error_at("upstream_patch", fmt::format("zone '{}': {}", name, e.message()));
    }
    return z;
  };
  fluid::OrientedZone sensing;
  if (t.has("pressure_zone")) {
    const std::string& name = t.get_string("pressure_zone");
    if (name == t.name() ||
        std::find(jump_zones.begin(), jump_zones.end(), name) == jump_zones.end())
      throw t.error_at("pressure_zone",
                       fmt::format("'{}' is not another porous_medium or valve zone of the case "
                                   "(those: {})",
                                   name, fmt::join(jump_zones, ", ")));
    sensing = oriented(name, "pressure_zone");
  }
  std::vector<std::string> sensing_patches;
  if (t.has("pressure_patches")) {
    sensing_patches = t.get_string_array("pressure_patches");
    if (t.has("pressure_zone"))
      throw t.error_at("pressure_patches", "give pressure_zone or pressure_patches, not both");
    if (sensing_patches.size() != 2)
      throw t.error_at("pressure_patches",
                       fmt::format("has {} names: it needs two, [upstream, downstream]",
                                   sensing_patches.size()));
    for (const std::string& name : sensing_patches)
      if (mesh.find_patch(name) == nullptr) {
        std::vector<std::string> names;
        for (const mesh::Patch& p : mesh.patches()) names.push_back(p.name);
        throw t.error_at("pressure_patches", fmt::format("the mesh has no patch '{}' (patches: {})",
                                                         name, fmt::join(names, ", ")));
      }
  }
  try {
    auto valve = std::make_unique<fluid::Valve>(oriented(t.name(), {}), std::move(sensing), v,
                                                params.density, params.viscosity);
    if (!sensing_patches.empty())
      valve->sense_between_patches(sensing_patches[0], sensing_patches[1]);
    return valve;
  } catch (const config::CaseError&) {
    throw;
  } catch (const InputError& e) {
    throw t.error(e.message());
  }
}

// The porous_medium and valve zones (porous jump zones of the solver); several of each. The
// coupled solver's filter zones (read by its set-up) count among the zones that separate the
// valves' upstream and downstream sides: a by-pass valve beside a screen is in parallel with it.
JumpZones read_zones(const config::ResolvedConfig& cfg, const mesh::Mesh& mesh,
                     const fluid::FluidParams& params, bool steady,
                     const std::vector<mesh_gmsh::UnplacedGroup>& unplaced) {
  JumpZones zones;
  std::vector<const config::ResolvedTable*> valves;
  std::vector<Index> jump_faces;
  std::vector<std::string> jump_zones;
  for (const config::ResolvedTable& t : cfg.tables("zone")) {
    if (t.type() == "filter") {
      for (const mesh::FaceZone& z : mesh.face_zones()) {
        if (z.name != t.name()) continue;
        jump_faces.insert(jump_faces.end(), z.faces.begin(), z.faces.end());
        jump_zones.push_back(t.name());
      }
      continue;
    }
    if (t.type() != "porous_medium" && t.type() != "valve") continue;
    t.mark_used();
    const mesh::FaceZone& found = find_zone(t, mesh, t.name(), {}, unplaced);
    if (params.order != 1)
      throw t.error(
          fmt::format("a {} zone works at fluid.order = 1 only, not {}", t.type(), params.order));
    jump_faces.insert(jump_faces.end(), found.faces.begin(), found.faces.end());
    jump_zones.push_back(t.name());
    if (t.type() == "valve") {
      if (steady)
        throw t.error(
            "a valve zone needs a transient run (fluid.steady = false): it opens and "
            "re-seats from one time step to the next");
      valves.push_back(&t);
      continue;
    }
    PorousZone z{t.name(), found.faces, {}};
    z.params.permeability = t.get_real("permeability");
    z.params.thickness = t.get_real("thickness");
    z.params.inertial_resistance = t.get_real("inertial_resistance");
    zones.porous.push_back(std::move(z));
  }
  for (const config::ResolvedTable* t : valves)
    zones.valves.push_back(read_valve(*t, mesh, params, jump_faces, jump_zones));
  return zones;
}

// Cuts the mesh along every baffle zone; the names of the patches made, walls by default.
std::vector<std::string> cut_baffles(const config::ResolvedConfig& cfg,
                                     std::unique_ptr<mesh::Mesh>& mesh) {
  std::vector<std::string> sides;
  for (const config::ResolvedTable& t : cfg.tables("zone")) {
    if (t.type() != "baffle") continue;
    t.mark_used();
    const std::string a = t.name() + "_a", b = t.name() + "_b";
    try {
      mesh = std::make_unique<mesh::Mesh>(mesh::split_zone_into_baffle(*mesh, t.name(), a, b));
    } catch (const InputError& e) {
      throw t.error(e.message());
    }
    sides.push_back(a);
    sides.push_back(b);
  }
  return sides;
}

}  // namespace

FluidSetup build_fluid_setup(const config::ResolvedConfig& cfg) {
  FluidSetup s;
  CaseMesh case_mesh = build_case_mesh(cfg);
  s.mesh = std::make_unique<mesh::Mesh>(std::move(case_mesh.mesh));
  s.unplaced_groups = std::move(case_mesh.unplaced);
  s.params = read_fluid_params(cfg);
  std::vector<config::Diagnostic> problems;
  std::vector<std::string> baffle_sides;
  collect_problems(problems, [&] { baffle_sides = cut_baffles(cfg, s.mesh); });
  collect_problems(problems, [&] { read_time_keys(cfg, s); });
  collect_problems(problems, [&] {
    BoundarySetup b =
        build_boundary_conditions(cfg, *s.mesh, s.params.density, baffle_sides, s.unplaced_groups);
    s.boundary = std::make_unique<fluid::BoundaryConditions>(std::move(b.conditions));
    s.pumps = std::move(b.pumps);
  });
  collect_problems(problems, [&] {
    const bool given = cfg.entry("initial.velocity").origin != config::Origin::default_value ||
                       cfg.entry("initial.pressure").origin != config::Origin::default_value;
    if (!given) return;
    const expr::Constants constants = case_constants(cfg);
    s.initial_velocity = compile_vector_expression(cfg, "initial.velocity", constants);
    s.initial_pressure = compile_expression(cfg, "initial.pressure", constants);
  });
  collect_problems(problems, [&] {
    JumpZones zones = read_zones(cfg, *s.mesh, s.params, s.steady, s.unplaced_groups);
    s.porous_zones = std::move(zones.porous);
    s.valves = std::move(zones.valves);
  });
  collect_problems(problems, [&] {
    std::vector<const fluid::Valve*> valves;
    for (const auto& v : s.valves) valves.push_back(v.get());
    s.monitors = build_monitors(cfg, *s.mesh, s.params.density, valves);
  });
  if (!problems.empty()) throw config::CaseError(std::move(problems));
  return s;
}

std::unique_ptr<fluid::FluidSolver> make_fluid_solver(const FluidSetup& s) {
  auto f = std::make_unique<fluid::FluidSolver>(*s.mesh, s.params, *s.boundary);
  std::vector<fluid::PorousJumpZone> zones;
  for (const PorousZone& z : s.porous_zones) zones.push_back({z.name, z.faces, z.params});
  for (const auto& valve : s.valves) zones.push_back(valve->porous_jump_zone());
  if (!zones.empty()) f->set_porous_jumps(std::move(zones));
  if (s.initial_velocity) {
    const expr::VectorExpression u = *s.initial_velocity;
    const expr::Expression p = *s.initial_pressure;
    f->set_initial_condition([&u](const Vec3& x) { return u.evaluate_checked(x, 0.0); },
                             [&p](const Vec3& x) { return p.evaluate_checked(x, 0.0); });
  }
  return f;
}

std::string FluidSetup::summary() const {
  std::string text = fmt::format("  mesh     {}D, {} cells, {} faces; {}\n", mesh->dim(),
                                 mesh->n_cells(), mesh->n_faces(), mesh::quality_summary(*mesh));
  if (mesh::connected_region_sizes(*mesh).size() > 1)
    text += fmt::format("  warning  the mesh has {}\n", mesh::disconnected_regions_note(*mesh));
  for (const mesh_gmsh::UnplacedGroup& g : unplaced_groups)
    text += fmt::format("  warning  {}\n", unplaced_group_warning(g));
  text += fmt::format("  fluid    {}, MLS degree {}\n",
                      steady ? (params.algorithm == "simplec" ? "steady SIMPLEC" : "steady SIMPLE")
                             : fmt::format("transient {} {}, dt = {} s, {} steps", params.algorithm,
                                           params.time_scheme, time->dt, step_count(*time)),
                      params.order);
  std::vector<std::string> patches;
  for (const mesh::Patch& p : mesh->patches())
    patches.push_back(fmt::format("{} ({} faces)", p.name, p.size));
  text += fmt::format("  patches  {}\n", fmt::join(patches, ", "));
  if (!porous_zones.empty()) {
    std::vector<std::string> zones;
    for (const PorousZone& z : porous_zones)
      zones.push_back(fmt::format("{} ({} faces)", z.name, z.faces.size()));
    text += fmt::format("  zones    porous medium: {}\n", fmt::join(zones, ", "));
  }
  for (const auto& v : valves)
    text += fmt::format(
        "  valve    {} ({} faces): cracks at {:.6g} Pa across {}, re-seats below {:.6g} Pa, "
        "zeta = {:.6g}\n",
        v->name(), v->porous_jump_zone().faces.size(), v->params().cracking_pressure,
        v->sensing_zone(), v->params().reseat_pressure, v->params().loss_coefficient);
  for (const auto& pump : pumps)
    text += fmt::format("  pump     starts at Q = {:.6g} m^{}/s (inlet area {:.6g} m^{})\n",
                        pump->flow_rate(), mesh->dim(), pump->inlet_area(), mesh->dim() - 1);
  if (!monitors.empty()) {
    std::vector<std::string> names;
    for (const auto& m : monitors) names.push_back(m->name());
    text += fmt::format("  monitors {}\n", fmt::join(names, ", "));
  }
  return text;
}

}  // namespace frazil::app
