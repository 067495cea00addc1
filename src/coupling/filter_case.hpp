#pragma once
// The paper's filter-clogging case (Marechal et al. 2014 §4; references.md §14), the job
// `make demo` runs: a 2D channel 10 cm x 2.5 cm, an ideal filter at mid-length (a blocking
// plane for the particles, transparent to the fluid), fuel at 0.1 m/s carrying ice particles
// (917 kg/m^3, porosity 0.5, radii U[150, 250] um, 10 000 ppm of ice volume), gravity,
// dt = 1 ms, 3000 steps.
//
// The CLI calls run_filter_case(params, out_dir, callbacks) (filter_case.cpp; the parameters in
// filter_case_params.cpp). The runner writes out_dir/series.csv (one row per step, columns
// kFilterSeriesColumns of filter_monitors.hpp) and hands snapshots (at params.snapshot_times
// and at the end) to callbacks.on_snapshot, which the app uses to write VTK (io) and figure
// data (render): coupling sits below io and render, so it only gives plain arrays. For the same
// reason checkpoints are the app's: callbacks.on_restart restores an earlier run's state into
// the case's objects before the first step, callbacks.after_step sees them after each step
// (app/runners/coupled_checkpoint.hpp) and may stop the run there, callbacks.before_step sees
// them before each step and callbacks.on_failed_step when a step throws RunError (the app keeps
// the last good state and writes it).

#include <filesystem>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "coupling/coupled_step.hpp"
#include "coupling/coupling_params.hpp"
#include "coupling/deposit_monitor.hpp"
#include "coupling/filter_monitors.hpp"
#include "coupling/injection.hpp"
#include "coupling/stall_monitor.hpp"
#include "fluid/fluid_params.hpp"
#include "fluid/porous_jump.hpp"
#include "fluid/pump_curve_inlet.hpp"
#include "particles/particle_system_config.hpp"

namespace frazil::coupling {

struct FilterCaseParams {
  std::string name = "filter2d";
  // --- geometry (m) and mesh -----------------------------------------------------------------
  Real length = 0.10, height = 0.025, filter_x = 0.05;
  Index nx = 100, ny = 25;  // 1 mm cells, larger than the particles (paper)
  // --- fluid ---------------------------------------------------------------------------------
  Real inlet_velocity = 0.1;  // m/s, uniform (pump curve: the initial one)
  // Inlet: fixed uniform velocity (default) or a pump curve, whose operating point against the
  // current pressure drop sets the uniform velocity each step (fluid/pump_curve_inlet.hpp), so
  // the flow rate drops as the filter clogs. Q is per unit depth (m^2/s).
  std::optional<fluid::PumpCurve> pump_curve;  // set: pump-curve inlet
  Real pump_relaxation = 0.5;                  // under-relaxation of the operating point, (0, 1]
  fluid::FluidParams fluid = default_fluid();  // density 850, viscosity 1e-3, transient SIMPLE
  // The filter medium's own resistance: a porous jump on the filter faces,
  // dp = (mu t/K) u_n + 1/2 C2 rho t u_n^2 (fluid/porous_jump.hpp). Unset (the default): the
  // paper's ideal filter, transparent to the fluid. Needs fluid.order = 1.
  std::optional<fluid::PorousJumpParams> filter_medium;
  // --- particles -----------------------------------------------------------------------------
  InjectionParams injection = default_injection();
  particles::ParticleSystemConfig particles = default_particles();
  // --- coupling ------------------------------------------------------------------------------
  CouplingParams coupling;  // consistent mode by default; use_paper_mode() for the paper's
  // --- time and output -----------------------------------------------------------------------
  Real dt = 1e-3;
  long steps = 3000;
  std::vector<Real> snapshot_times{0.5, 1.0, 2.0, 3.0};
  bool write_series = true;
  // --- stop on a stalled run (stall_monitor.hpp) ---------------------------------------------
  // stall_steps consecutive steps with SIMPLE at its outer-iteration cap and a residual above
  // stall_residual_factor x fluid.outer_tolerance, or with the contact solver at its cap, stop
  // the run with RunError (series.csv kept up to that step; 0: never).
  int stall_steps = 50;
  Real stall_residual_factor = 10;

  static fluid::FluidParams default_fluid();
  static InjectionParams default_injection();
  static particles::ParticleSystemConfig default_particles();
  // The shortened case of the regression tests (docs/validation/coupling.md §5): a 2 cm x 1 cm
  // channel, filter at 1 cm, 1 mm cells (20 x 10), 50 000 ppm so that a deposit forms in 0.4 s,
  // 400 steps, no snapshots.
  void use_short_case();
  // Switches coupling, particle drag law, added mass (none) and fluid sink viscosity to the
  // paper's model.
  void use_paper_mode();
  void use_consistent_mode();
  void validate() const;  // InputError naming the field
  StallLimits stall_limits() const;
};

// What a snapshot hands to the app (plain arrays valid during the callback).
struct FilterSnapshot {
  Real time = 0;
  const mesh::Mesh* mesh = nullptr;
  const fluid::VectorField* velocity = nullptr;
  std::span<const Real> pressure, solid_fraction, viscosity;
  std::span<const Vec3> particle_position, particle_velocity, particle_contact_force;
  std::span<const Real> particle_radius;
  std::span<const particles::ParticleState> particle_state;
  std::span<const char> particle_in_deposit;
  const particles::contact::ContactForceNetwork* contacts = nullptr;
};

// The snapshot of a coupled run at `time` (particle_in_deposit left empty).
FilterSnapshot coupled_snapshot(Real time, const mesh::Mesh& mesh, const fluid::FluidSolver& fluid,
                                const particles::ParticleSystem& parts, const CoupledSystem& sys);

// The objects of a running case, for a checkpoint to read and a restart to restore
// (app/runners/coupled_checkpoint.hpp): everything that carries from one step to the next.
// `pump` is null with a fixed inlet.
struct FilterCaseObjects {
  const mesh::Mesh* mesh = nullptr;
  fluid::FluidSolver* fluid = nullptr;
  fluid::PumpCurveInlet* pump = nullptr;
  particles::ParticleSystem* particles = nullptr;
  CoupledSystem* coupled = nullptr;
  FilterMonitor* monitor = nullptr;
  StallMonitor* stall = nullptr;
};

// Where a restarted run continues: the steps done and the rows of series.csv they wrote.
struct FilterResume {
  long steps_done = 0;
  std::size_t series_rows = 0;
};

struct FilterCallbacks {
  std::function<void(const FilterSnapshot&)> on_snapshot;
  std::function<void(const FilterMonitors&)> on_step;
  std::function<void(const std::string&)> on_warning;  // counted events (alpha cap, ...)
  // Before the first step: restores an earlier run's state into the objects and says where it
  // stopped (unset: a new run). series.csv keeps the rows it names and goes on after them.
  std::function<FilterResume(const FilterCaseObjects&)> on_restart;
  // After each step and its outputs, with the steps done and the rows of series.csv (a
  // checkpoint's moment): true stops the run there, after a snapshot of that state if none
  // was due (an interrupted run).
  std::function<bool(const FilterCaseObjects&, long steps_done, std::size_t series_rows)>
      after_step;
  // Before each step, with the steps done and the rows of series.csv (the state a failed step
  // goes back to).
  std::function<void(const FilterCaseObjects&, long steps_done, std::size_t series_rows)>
      before_step;
  // A step threw `error` (divergence, a failed solver, a particle non-finite or lost): called
  // before the error leaves run_filter_case, with the objects as the failed step left them; it
  // may throw an error of its own instead.
  std::function<void(const FilterCaseObjects&, const RunError& error)> on_failed_step;
};

struct FilterCaseResult {
  long steps = 0;
  FilterMonitors last;
  Real max_pressure_drop = 0;
  Index capped_cell_events = 0;  // sum over steps of capped cells
  Index crossed_filter = 0;      // particles found downstream of the filter (must be 0)
  Real max_alpha = 0;            // over the run, after the cap
  Real balance_error = 0;        // exchange balance at the end (relative)
  Real wall_seconds = 0;
  std::vector<PhaseTime> phases;  // wall time per stage
  bool stopped = false;           // after_step asked to stop (at `steps`)
};

// The case's channel mesh (mesh::make_channel_2d with the filter's face zone).
mesh::Mesh make_filter_mesh(const FilterCaseParams& params);

FilterCaseResult run_filter_case(const FilterCaseParams& params,
                                 const std::filesystem::path& out_dir,
                                 const FilterCallbacks& callbacks = {});

}  // namespace frazil::coupling
