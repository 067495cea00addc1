#include "app/setup/coupled_setup.hpp"

#include <algorithm>
#include <limits>

#include <fmt/format.h>

#include "app/setup/collect_problems.hpp"
#include "app/setup/mesh_setup.hpp"
#include "app/setup/particle_setup.hpp"
#include "core/config_reader.hpp"
#include "core/suggest.hpp"

namespace frazil::app {
namespace {

using particles::PlaneInteraction;

// The seed of an injector that gives none: the paper's, plus its rank, so that two injectors
// do not draw the same sequence.
constexpr std::uint64_t kDefaultSeed = 20140401;

// Inlets and outlets let the particles go; walls, slip and symmetry patches hold them.
PlaneInteraction default_interaction(const std::string& boundary_type) {
  const bool open = boundary_type == "velocity_inlet" || boundary_type == "pressure_inlet" ||
                    boundary_type == "pump_inlet" || boundary_type == "pressure_outlet";
  return open ? PlaneInteraction::escape : PlaneInteraction::block;
}

std::vector<coupling::ParticleRule> patch_rules(const config::ResolvedConfig& cfg,
                                                const mesh::Mesh& mesh) {
  std::vector<coupling::ParticleRule> rules;
  for (const mesh::Patch& patch : mesh.patches()) {
    coupling::ParticleRule rule;
    rule.name = patch.name;
    // A patch without a table is a side of a baffle: a wall.
    if (const config::ResolvedTable* t = cfg.find_table("boundary", patch.name)) {
      rule.interaction = t->has("particles")
                             ? particles::plane_interaction_from_name(t->get_string("particles"))
                             : default_interaction(t->type());
    }
    rules.push_back(rule);
  }
  return rules;
}

std::string zone_names(const mesh::Mesh& mesh) {
  std::vector<std::string> names;
  for (const mesh::FaceZone& z : mesh.face_zones()) names.push_back(z.name);
  return names.empty() ? std::string("none") : fmt::format("{}", fmt::join(names, ", "));
}

const mesh::FaceZone* zone_named(const mesh::Mesh& mesh, const std::string& name) {
  for (const mesh::FaceZone& z : mesh.face_zones())
    if (z.name == name) return &z;
  return nullptr;
}

// [zone.<name>] type filter: the particle rule, and the medium's jump among the porous zones.
void read_filters(const config::ResolvedConfig& cfg, CoupledSetup& s) {
  const mesh::Mesh& mesh = *s.fluid.mesh;
  for (const config::ResolvedTable& t : cfg.tables("zone")) {
    if (t.type() != "filter") continue;
    t.mark_used();
    const mesh::FaceZone* zone = zone_named(mesh, t.name());
    if (zone == nullptr)
      throw t.error(fmt::format("the mesh has no face zone '{}'{} (zones: {})", t.name(),
                                unplaced_group_note(s.fluid.unplaced_groups, t.name()),
                                zone_names(mesh)));
    if (zone->faces.empty())
      throw t.error(fmt::format("the face zone '{}' has no faces", t.name()));
    FilterZoneSetup f;
    f.name = t.name();
    coupling::ParticleRule rule;
    rule.name = t.name();
    rule.zone = true;
    if (t.get_string("particles") == "sieve") {
      if (!t.has("cut_diameter"))
        throw t.error_at("particles", "a sieve needs cut_diameter, the smallest diameter stopped");
      f.cut_diameter = t.get_real("cut_diameter");
      rule.interaction = PlaneInteraction::sieve;
      rule.cut_diameter = f.cut_diameter;
    } else if (t.has("cut_diameter")) {
      throw t.error_at("cut_diameter", "is used only with particles = \"sieve\"");
    }
    if (t.get_string("fluid") == "porous_jump") {
      for (const char* key : {"permeability", "thickness"})
        if (!t.has(key))
          throw t.error_at("fluid", fmt::format("the porous jump needs {} (and {})", key,
                                                "permeability, thickness"));
      if (s.fluid.params.order != 1)
        throw t.error_at("fluid", fmt::format("the porous jump works at fluid.order = 1 only, "
                                              "not {}",
                                              s.fluid.params.order));
      if (!s.fluid.porous_zones.empty())
        throw t.error(fmt::format("one porous zone per case for now ({} is the first)",
                                  s.fluid.porous_zones.front().name));
      PorousZone pz{t.name(), zone->faces, {}};
      pz.params.permeability = t.get_real("permeability");
      pz.params.thickness = t.get_real("thickness");
      if (t.has("inertial_resistance"))
        pz.params.inertial_resistance = t.get_real("inertial_resistance");
      s.fluid.porous_zones.push_back(std::move(pz));
      f.porous_jump = true;
    } else {
      for (const char* key : {"permeability", "thickness", "inertial_resistance"})
        if (t.has(key)) throw t.error_at(key, "is used only with fluid = \"porous_jump\"");
    }
    s.filters.push_back(f);
    s.particle_rules.push_back(rule);
  }
}

Vec3 patch_centroid(const mesh::Mesh& mesh, const mesh::Patch& patch) {
  Vec3 sum = Vec3::Zero();
  Real area = 0;
  for (Index f = patch.start; f < patch.start + patch.size; ++f) {
    sum += mesh.face_area(f) * mesh.face_centroid(f);
    area += mesh.face_area(f);
  }
  return area > 0 ? Vec3(sum / area) : sum;
}

coupling::InjectionParams read_injector(const config::ResolvedTable& t, const mesh::Mesh& mesh,
                                        std::size_t rank) {
  t.mark_used();
  coupling::InjectionParams p;
  p.name = t.name();
  p.patch = t.get_string("patch");
  if (mesh.find_patch(p.patch) == nullptr) {
    std::vector<std::string> names;
    for (const mesh::Patch& patch : mesh.patches()) names.push_back(patch.name);
    std::string message = fmt::format("the mesh has no patch '{}'", p.patch);
    if (auto guess = closest_match(p.patch, names))
      message += fmt::format("; did you mean '{}'?", *guess);
    throw t.error_at("patch", fmt::format("{} (patches: {})", message, fmt::join(names, ", ")));
  }
  if (t.has("concentration_ppm")) {
    p.concentration_ppm = t.get_real("concentration_ppm");
    if (t.has("mass_flow_time")) throw t.error_at("mass_flow_time", "is used only with mass_flow");
  } else {
    if (!t.has("mass_flow_time"))
      throw t.error_at("mass_flow", "needs mass_flow_time, the times of the table");
    p.mass_flow_time = t.get_real_array("mass_flow_time");
    p.mass_flow = t.get_real_array("mass_flow");
    if (p.mass_flow.size() != p.mass_flow_time.size() || p.mass_flow.size() < 2)
      throw t.error_at("mass_flow",
                       fmt::format("has {} values and mass_flow_time {}: the table needs the "
                                   "same number of each, at least 2",
                                   p.mass_flow.size(), p.mass_flow_time.size()));
  }
  p.depth = t.get_real("depth");
  read_release_keys(t, "", p);
  p.seed = t.has("seed") ? static_cast<std::uint64_t>(t.get_int("seed")) : kDefaultSeed + rank;
  try {
    p.validate();
  } catch (const InputError& e) {
    throw t.error(e.message());
  }
  return p;
}

// The in-radius of each cell, dim V / (its faces' area): exact for triangles, tetrahedra,
// squares and cubes (any polytope with an inscribed sphere), a fair size for the others.
std::vector<Real> cell_in_radii(const mesh::Mesh& mesh) {
  std::vector<Real> r(static_cast<std::size_t>(mesh.n_cells()));
  for (Index c = 0; c < mesh.n_cells(); ++c) {
    Real surface = 0;
    for (Index f : mesh.cell_faces(c)) surface += mesh.face_area(f);
    r[c] = mesh.dim() * mesh.cell_volume(c) / surface;
  }
  return r;
}

// Particles larger than their cells are not what the closures are for (the paper's cells are
// larger than its particles). Most cells too small is an error; a few (slivers of a tetrahedral
// mesh) a warning for the summary, with their count and the smallest.
void check_particle_size(const mesh::Mesh& mesh, const config::ResolvedTable& injector, Real r_max,
                         std::vector<std::string>& warnings) {
  const std::vector<Real> r = cell_in_radii(mesh);
  std::vector<Real> sorted = r;
  std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
  const Real median = sorted[sorted.size() / 2];
  if (!(r_max < median))
    throw injector.error_at(
        "r_max", fmt::format("particles of radius up to {} m do not fit the mesh's cells, whose "
                             "median in-radius is {:.4g} m; r_max must be below it (a coarser "
                             "mesh, or smaller particles)",
                             r_max, median));
  const auto smallest = std::min_element(r.begin(), r.end());
  const auto small = std::count_if(r.begin(), r.end(), [&](Real x) { return x <= r_max; });
  if (small == 0) return;
  const Index c = static_cast<Index>(smallest - r.begin());
  const Vec3& x = mesh.cell_centroid(c);
  warnings.push_back(fmt::format(
      "{} of {} cells have an in-radius below {} = {} m (the smallest {:.4g} m, cell {} at "
      "({:.4g}, {:.4g}, {:.4g})): the solid fraction may be capped there",
      small, mesh.n_cells(), injector.display_name("r_max"), r_max, *smallest, c, x[0], x[1],
      x[2]));
}

void read_deposit_monitors(const config::ResolvedConfig& cfg, CoupledSetup& s) {
  std::vector<config::Diagnostic> problems;
  for (const config::ResolvedTable& t : cfg.tables("monitor")) {
    if (t.type() != "deposit") continue;
    t.mark_used();
    DepositMonitorSetup d{t.name(), t.get_string("zone"), t.get_int("every_steps"),
                          t.has("size_classes") ? t.get_real_array("size_classes")
                                                : default_size_classes(s.injectors)};
    const bool known = std::any_of(s.filters.begin(), s.filters.end(),
                                   [&](const FilterZoneSetup& f) { return f.name == d.zone; });
    if (!known) {
      std::vector<std::string> names;
      for (const FilterZoneSetup& f : s.filters) names.push_back(f.name);
      problems.push_back({t.where("zone"),
                          fmt::format("{}: '{}' is not a filter zone (filters: {})",
                                      t.display_name("zone"), d.zone,
                                      names.empty() ? std::string("none, give [zone.<name>] "
                                                                  "type = \"filter\"")
                                                    : fmt::format("{}", fmt::join(names, ", ")))});
      continue;
    }
    s.deposits.push_back(std::move(d));
  }
  if (!problems.empty()) throw config::CaseError(std::move(problems));
}

// The by-pass valves stop the particles while shut: a sieve of cut 0 (runners/coupled.cpp opens
// it with the valve).
void add_valve_rules(CoupledSetup& s) {
  for (const auto& valve : s.fluid.valves) {
    coupling::ParticleRule rule;
    rule.name = valve->name();
    rule.zone = true;
    rule.interaction = PlaneInteraction::sieve;
    rule.cut_diameter = 0;
    s.particle_rules.push_back(rule);
  }
}

void read_passage_monitors(const config::ResolvedConfig& cfg, CoupledSetup& s) {
  std::vector<std::string> names;
  for (const FilterZoneSetup& f : s.filters) names.push_back(f.name);
  for (const auto& valve : s.fluid.valves) names.push_back(valve->name());
  std::vector<config::Diagnostic> problems;
  for (const config::ResolvedTable& t : cfg.tables("monitor")) {
    if (t.type() != "passage") continue;
    t.mark_used();
    PassageMonitorSetup m{t.name(), t.get_string("zone"), t.get_int("every_steps"),
                          t.has("size_classes") ? t.get_real_array("size_classes")
                                                : default_size_classes(s.injectors)};
    if (std::find(names.begin(), names.end(), m.zone) == names.end()) {
      problems.push_back({t.where("zone"),
                          fmt::format("{}: '{}' is not a filter or valve zone (they are: {})",
                                      t.display_name("zone"), m.zone,
                                      names.empty() ? std::string("none")
                                                    : fmt::format("{}", fmt::join(names, ", ")))});
      continue;
    }
    s.passages.push_back(std::move(m));
  }
  if (!problems.empty()) throw config::CaseError(std::move(problems));
}

}  // namespace

std::vector<Real> default_size_classes(const std::vector<coupling::InjectionParams>& injectors) {
  if (injectors.empty()) return {};
  Real lo = injectors.front().r_min, hi = injectors.front().r_max;
  for (const coupling::InjectionParams& i : injectors) {
    lo = std::min(lo, i.r_min);
    hi = std::max(hi, i.r_max);
  }
  if (!(hi > lo)) return {lo * (1 - 1e-6), lo * (1 + 1e-6)};
  constexpr int n = 5;
  std::vector<Real> edges(n + 1);
  for (int k = 0; k < n; ++k) edges[k] = lo + (hi - lo) * k / n;
  edges[n] = hi;
  return edges;
}

bool is_coupled_case_on_any_mesh(const config::ResolvedConfig& config) {
  return !config.tables("boundary").empty() || !config.tables("injector").empty();
}

CoupledSetup build_coupled_setup(const config::ResolvedConfig& cfg, const RunSettings& run) {
  CoupledSetup s;
  s.fluid = build_fluid_setup(cfg);
  if (s.fluid.steady)
    throw cfg.error_at("fluid.steady", "a coupled run is transient: must be false");
  const mesh::Mesh& mesh = *s.fluid.mesh;
  std::vector<config::Diagnostic> problems;
  collect_problems(problems, [&] {
    s.particles.dim = mesh.dim();
    apply_coupled_model_keys(cfg, run, s.fluid.params, s.particles, s.coupling);
    s.stall = read_stall_limits(cfg, s.fluid.params);
  });
  collect_problems(problems, [&] { s.particle_rules = patch_rules(cfg, mesh); });
  collect_problems(problems, [&] { read_filters(cfg, s); });
  add_valve_rules(s);
  const auto& tables = cfg.tables("injector");
  for (std::size_t k = 0; k < tables.size(); ++k) {
    collect_problems(problems, [&] {
      s.injectors.push_back(read_injector(tables[k], mesh, k));
      check_particle_size(mesh, tables[k], s.injectors.back().r_max, s.warnings);
    });
  }
  // The deposit monitors weigh the ice at one density.
  for (std::size_t k = 1; k < s.injectors.size(); ++k)
    if (s.injectors[k].ice_density != s.injectors.front().ice_density)
      problems.push_back(
          {tables[k].where("ice_density"),
           fmt::format("{} = {} differs from the first injector's {} kg/m^3: one "
                       "ice density per case for now",
                       tables[k].display_name("ice_density"), s.injectors[k].ice_density,
                       s.injectors.front().ice_density)});
  if (tables.empty())
    problems.push_back({SourceLocation{cfg.source_name(), 0, 0},
                        "a coupled case needs at least one [injector.<name>] table (type = "
                        "\"patch\", patch = the patch the particles enter through)"});
  collect_problems(problems, [&] { read_deposit_monitors(cfg, s); });
  collect_problems(problems, [&] { read_passage_monitors(cfg, s); });
  if (!problems.empty()) throw config::CaseError(std::move(problems));

  s.upstream_point = patch_centroid(mesh, *mesh.find_patch(s.injectors.front().patch));
  for (coupling::ParticleRule& rule : s.particle_rules)
    if (rule.zone) rule.particles_side = s.upstream_point;
  return s;
}

std::string CoupledSetup::summary() const {
  std::string text = fluid.summary();
  std::vector<std::string> rules;
  for (const coupling::ParticleRule& r : particle_rules) {
    if (r.zone) continue;
    rules.push_back(fmt::format("{} {}", r.name, particles::plane_interaction_name(r.interaction)));
  }
  text += fmt::format("  particles {}D; patches: {}\n", particles.dim, fmt::join(rules, ", "));
  for (const FilterZoneSetup& f : filters)
    text += fmt::format(
        "  filter   {}: {}, {}\n", f.name,
        f.cut_diameter > 0 ? fmt::format("sieve, cut {} m", f.cut_diameter) : std::string("ideal"),
        f.porous_jump ? "porous jump" : "transparent to the fluid");
  for (const coupling::InjectionParams& i : injectors)
    text += fmt::format("  injector {} on patch {}: {}, radii [{}, {}] m\n", i.name, i.patch,
                        i.mass_flow.empty()
                            ? fmt::format("{} ppm of its inflow", i.concentration_ppm)
                            : fmt::format("mass-flow table of {} points", i.mass_flow.size()),
                        i.r_min, i.r_max);
  for (const DepositMonitorSetup& d : deposits)
    text += fmt::format("  deposit  monitor {} on {}\n", d.name, d.zone);
  for (const PassageMonitorSetup& p : passages)
    text += fmt::format("  passage  monitor {} on {}\n", p.name, p.zone);
  for (const std::string& w : warnings) text += fmt::format("  warning  {}\n", w);
  return text;
}

}  // namespace frazil::app
