#pragma once
// The monitors of a fluid case, built from its [monitor.<name>] tables (schema/monitor.cpp):
// patches and zones are checked against the mesh, points located in it and formulas compiled
// at set-up, so `frazil check` finds every problem before a run.

#include <memory>
#include <vector>

#include "app/monitors/monitor.hpp"
#include "core/resolved_config.hpp"
#include "fluid/valve.hpp"
#include "mesh/mesh.hpp"

namespace frazil::app {

// `density` is the fluid's (force coefficients); `valves` those a valve monitor may watch.
// Throws config::CaseError listing every problem. The mesh and valves must outlive the monitors.
std::vector<std::unique_ptr<Monitor>> build_monitors(
    const config::ResolvedConfig& config, const mesh::Mesh& mesh, Real density,
    const std::vector<const fluid::Valve*>& valves = {});

}  // namespace frazil::app
