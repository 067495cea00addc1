#include "app/setup/boundary_setup.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "app/setup/case_expressions.hpp"
#include "app/setup/mesh_setup.hpp"
#include "core/config_reader.hpp"
#include "core/suggest.hpp"
#include "fluid/inlet_profiles.hpp"

namespace frazil::app {
namespace {

fluid::VelocityProfile velocity_of(const expr::VectorExpression& u) {
  if (u.is_constant()) {
    const Vec3 value = u(Vec3::Zero(), 0.0);
    return [value](const Vec3&, Real) { return value; };
  }
  return [u](const Vec3& x, Real t) { return u.evaluate_checked(x, t); };
}

fluid::PatchBc pressure_condition(const config::ResolvedTable& table, bool inlet,
                                  const expr::Constants& constants) {
  const expr::Expression p = compile_expression(table, "pressure", constants);
  const bool total = inlet && table.get_bool("total");
  if (p.is_constant()) {
    const Real value = p(Vec3::Zero(), 0.0);
    if (total) return fluid::PatchBc::total_pressure_inlet(value);
    return inlet ? fluid::PatchBc::pressure_inlet(value) : fluid::PatchBc::pressure_outlet(value);
  }
  fluid::PressureProfile profile = [p](const Vec3& x, Real t) { return p.evaluate_checked(x, t); };
  if (total) return fluid::PatchBc::total_pressure_inlet(std::move(profile));
  return inlet ? fluid::PatchBc::pressure_inlet(std::move(profile))
               : fluid::PatchBc::pressure_outlet(std::move(profile));
}

fluid::PatchBc velocity_inlet(const config::ResolvedTable& table, const mesh::Mesh& mesh,
                              const expr::Constants& constants) {
  if (table.has("velocity")) {
    if (table.entry("profile").origin != config::Origin::default_value)
      throw table.error_at("profile", "is used only with mean_speed, not with velocity");
    return fluid::PatchBc::velocity_inlet(
        velocity_of(compile_vector_expression(table, "velocity", constants)));
  }
  const Real mean = table.get_real("mean_speed");
  try {
    return table.get_string("profile") == "parabolic"
               ? fluid::fully_developed_inlet(mesh, table.name(), mean)
               : fluid::uniform_normal_inlet(mesh, table.name(), mean);
  } catch (const InputError& e) {
    throw table.error_at("profile", e.message());
  }
}

// A quadratic curve (pump_dp0, pump_q0) or a table (table_q, table_dp): exactly one.
fluid::PumpCurve pump_curve(const config::ResolvedTable& t) {
  const bool quadratic = t.has("pump_dp0") || t.has("pump_q0");
  const bool table = t.has("table_q") || t.has("table_dp");
  if (quadratic == table)
    throw t.error(
        "a pump curve needs either pump_dp0 and pump_q0 (quadratic) or table_q and "
        "table_dp (a table), not both and not neither");
  const auto both = [&](const char* a, const char* b) {
    for (const char* key : {a, b})
      if (!t.has(key)) throw t.error(fmt::format("the pump curve needs {} with {}", a, b));
  };
  if (quadratic) {
    both("pump_dp0", "pump_q0");
    return fluid::PumpCurve::quadratic(t.get_real("pump_dp0"), t.get_real("pump_q0"));
  }
  both("table_q", "table_dp");
  const auto& q = t.get_real_array("table_q");
  const auto& dp = t.get_real_array("table_dp");
  if (const auto problem = fluid::check_pump_table(q, dp))
    throw t.error_at(
        problem->array == fluid::PumpTableProblem::Array::flow_rate ? "table_q" : "table_dp",
        problem->message);
  return fluid::PumpCurve::table(q, dp);
}

std::unique_ptr<fluid::PumpCurveInlet> pump_inlet(const config::ResolvedConfig& config,
                                                  const config::ResolvedTable& t,
                                                  const mesh::Mesh& mesh, Real density) {
  if (config.get_bool("fluid.steady"))
    throw t.error("a pump_inlet needs a transient run (fluid.steady = false)");
  fluid::PumpCurveInletSettings settings;
  settings.inlet = t.name();
  settings.outlet = t.get_string("outlet");
  if (mesh.find_patch(settings.outlet) == nullptr)
    throw t.error_at("outlet", fmt::format("the mesh has no patch '{}'", settings.outlet));
  settings.relaxation = t.get_real("relaxation");
  if (t.has("initial_flow_rate")) settings.initial_flow_rate = t.get_real("initial_flow_rate");
  fluid::PumpCurve curve = pump_curve(t);
  try {
    return std::make_unique<fluid::PumpCurveInlet>(mesh, std::move(curve), settings, density);
  } catch (const InputError& e) {
    throw t.error(e.message());
  }
}

fluid::PatchBc condition_of(const config::ResolvedTable& table, const mesh::Mesh& mesh,
                            const expr::Constants& constants) {
  const std::string& type = table.type();
  if (type == "velocity_inlet") return velocity_inlet(table, mesh, constants);
  if (type == "pressure_outlet") return pressure_condition(table, false, constants);
  if (type == "pressure_inlet") return pressure_condition(table, true, constants);
  if (type == "wall") {
    if (!table.has("velocity")) return fluid::PatchBc::no_slip_wall();
    fluid::PatchBc bc = fluid::PatchBc::no_slip_wall();
    bc.velocity = velocity_of(compile_vector_expression(table, "velocity", constants));
    return bc;
  }
  return fluid::PatchBc::symmetry();  // slip and symmetry
}

}  // namespace

BoundarySetup build_boundary_conditions(const config::ResolvedConfig& config,
                                        const mesh::Mesh& mesh, Real density,
                                        const std::vector<std::string>& default_walls,
                                        const std::vector<mesh_gmsh::UnplacedGroup>& unplaced) {
  std::vector<std::string> patch_names;
  for (const mesh::Patch& patch : mesh.patches()) patch_names.push_back(patch.name);
  std::vector<config::Diagnostic> problems;
  BoundarySetup setup{fluid::BoundaryConditions(mesh), {}};
  const expr::Constants constants = case_constants(config);
  for (const config::ResolvedTable& table : config.tables("boundary")) {
    table.mark_used();
    if (mesh.find_patch(table.name()) == nullptr) {
      std::string message = fmt::format("the mesh has no patch '{}'", table.name());
      const std::string note = unplaced_group_note(unplaced, table.name());
      if (!note.empty())
        message += note;
      else if (auto guess = closest_match(table.name(), patch_names))
        message += fmt::format("; did you mean '{}'?", *guess);
      message += fmt::format(" (patches: {})", fmt::join(patch_names, ", "));
      problems.push_back({table.header(), fmt::format("{}: {}", table.title(), message)});
      continue;
    }
    try {
      if (table.type() == "pump_inlet") {
        setup.pumps.push_back(pump_inlet(config, table, mesh, density));
        setup.conditions.set(table.name(), setup.pumps.back()->boundary_condition());
      } else {
        setup.conditions.set(table.name(), condition_of(table, mesh, constants));
      }
    } catch (const InputError& e) {
      problems.push_back({e.where(), e.message()});
    }
  }
  // A missing table is reported where the others are, for the user to add it there.
  const auto& tables = config.tables("boundary");
  const SourceLocation where =
      tables.empty() ? SourceLocation{config.source_name(), 0, 0} : tables.front().header();
  for (const mesh::Patch& patch : mesh.patches()) {
    if (config.find_table("boundary", patch.name) != nullptr) continue;
    if (std::find(default_walls.begin(), default_walls.end(), patch.name) != default_walls.end()) {
      setup.conditions.set(patch.name, fluid::PatchBc::no_slip_wall());
      continue;
    }
    problems.push_back(
        {where,
         fmt::format(
             "patch '{}' ({} faces) has no boundary condition: add a table [boundary.{}] "
             "with a type (velocity_inlet, pressure_outlet, pressure_inlet, pump_inlet, wall, "
             "slip, symmetry); every patch needs one",
             patch.name, patch.size, config::toml_key(patch.name))});
  }
  if (!problems.empty()) throw config::CaseError(std::move(problems));
  return setup;
}

}  // namespace frazil::app
