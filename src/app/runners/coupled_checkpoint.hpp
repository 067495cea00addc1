#pragma once
// The checkpoint of a coupled run (solver = "coupled", the filter case; io/checkpoint_file.hpp;
// records listed in docs/checkpoint-format.md): the fluid solver's records and the pump's, as
// a fluid run writes them (fluid_checkpoint.hpp), and what else carries from one coupled step
// to the next — the particles (every array of the store, the next id), the warm-start contact
// multipliers and the last contact network, the coupling's arrays by particle id and the owed
// impulse of the momentum exchange, the injector with its random generator, the stall monitor
// and the run's totals — and how far the outputs had got (rows of series.csv, the entries of
// fields.pvd, particles.pvd and contacts.pvd). A text record names the case (mesh, fluid
// model, inlet, filter medium, coupling, particle and injection models): a restart with
// another case, or with a checkpoint of the fluid solver, is refused naming what differs;
// [time] and [output] may change.

#include <cstdint>
#include <string>

#include "app/runners/snapshot_output.hpp"
#include "coupling/filter_case.hpp"
#include "io/checkpoint_file.hpp"
#include "mesh/mesh.hpp"

namespace frazil::app {

// Where the outputs of the run stood at the checkpoint.
struct CoupledRunProgress {
  std::int64_t step = 0;         // steps done
  std::int64_t series_rows = 0;  // rows of series.csv
  SnapshotOutput::Collections snapshots;
};

// "key = value" lines naming the case: mesh signature and models.
std::string coupled_case_identity(const coupling::FilterCaseParams& params, const mesh::Mesh& mesh);

// `identity`: coupled_case_identity of the run's case (computed once per run: it hashes the mesh).
io::CheckpointFile make_coupled_checkpoint(const std::string& identity,
                                           const coupling::FilterCaseObjects& objects,
                                           const CoupledRunProgress& progress);

// Throws InputError naming the file when the checkpoint is from another case (or solver):
// every line of the identity that differs, with both values.
void check_coupled_checkpoint(const io::CheckpointFile& checkpoint,
                              const coupling::FilterCaseParams& params);

// Restores every object of the case from `checkpoint` and returns the outputs' progress.
// Throws InputError naming the file for another case or a record that is missing or has the
// wrong size.
CoupledRunProgress restore_coupled_checkpoint(const io::CheckpointFile& checkpoint,
                                              const std::string& identity,
                                              const coupling::FilterCaseObjects& objects);

}  // namespace frazil::app
