#pragma once
// The checkpoint of a transient fluid run (solver = "fluid"; io/checkpoint_file.hpp; records
// listed in docs/checkpoint-format.md): the solver's complete state (velocity, pressure, face
// fluxes and the two old time levels BDF2 needs, gradients, boundary values, porous jump
// values, the divergence check's reference), each pump inlet's history, each valve's state and
// events, and how far the outputs had got (rows of series.csv and of each monitor, the
// fields.pvd entries), so that a restart continues them without a duplicated or a missing row. A
// text record says which case it belongs to (the mesh's counts and a hash of its coordinates, the
// model: dimension, order, algorithm, time scheme, fluid properties, zones, pumps, monitors): a
// restart with another case is refused naming what differs; [time] and [output] may change.

#include <cstdint>
#include <vector>

#include "app/setup/fluid_setup.hpp"
#include "fluid/fluid_solver.hpp"
#include "io/checkpoint_file.hpp"
#include "io/pvd_collection.hpp"

namespace frazil::app {

// Where the outputs of the run stood at the checkpoint.
struct FluidRunProgress {
  std::int64_t step = 0;                         // steps done
  std::int64_t series_rows = 0;                  // rows of series.csv
  std::vector<std::int64_t> monitor_recordings;  // rows of each monitor, in setup order
  std::vector<io::PvdCollection::Entry> fields;  // the entries of fields.pvd
};

// "key = value" lines naming the case: mesh signature and model.
std::string fluid_case_identity(const FluidSetup& setup);

// The pieces the coupled solver's checkpoint shares (coupled_checkpoint.hpp):
// the mesh lines of case.identity (mesh.dimension ... mesh.patches);
std::string mesh_identity(const mesh::Mesh& mesh);
// InputError naming the file when the checkpoint's case.identity differs from `ours`: every line
// that differs, with both values;
void check_case_identity(const io::CheckpointFile& checkpoint, const std::string& ours);
// the solver's records (fluid.*), restored with a check of each record's size (InputError
// naming the file and the record);
void add_fluid_solver_records(io::CheckpointFile& checkpoint, const fluid::FluidSolver& fluid);
void restore_fluid_solver_records(const io::CheckpointFile& checkpoint, fluid::FluidSolver& fluid);
// the pump inlets' records (pump.history, pump.updates).
void add_pump_records(io::CheckpointFile& checkpoint,
                      const std::vector<const fluid::PumpCurveInlet*>& pumps);
void restore_pump_records(const io::CheckpointFile& checkpoint,
                          const std::vector<fluid::PumpCurveInlet*>& pumps);
// The valves' records (valve.state, valve.readings, valve.events); restoring gives the solver
// each valve's law. Without valves nothing is read.
void add_valve_records(io::CheckpointFile& checkpoint,
                       const std::vector<const fluid::Valve*>& valves);
void restore_valve_records(const io::CheckpointFile& checkpoint,
                           const std::vector<fluid::Valve*>& valves, fluid::FluidSolver& fluid);

// `identity`: fluid_case_identity(setup), computed once per run (it hashes the mesh).
io::CheckpointFile make_fluid_checkpoint(const std::string& identity, const FluidSetup& setup,
                                         const fluid::FluidSolver& fluid,
                                         const FluidRunProgress& progress);

// Throws InputError naming the file when the checkpoint is from another case: every line of
// the identity that differs, with both values.
void check_fluid_checkpoint(const io::CheckpointFile& checkpoint, const FluidSetup& setup);

// Restores the solver and the pumps from `checkpoint` and returns the outputs' progress. Throws
// InputError naming the file for another case (check_fluid_checkpoint) or a record that is
// missing or has the wrong size.
FluidRunProgress restore_fluid_checkpoint(const io::CheckpointFile& checkpoint,
                                          const FluidSetup& setup, fluid::FluidSolver& fluid);

}  // namespace frazil::app
