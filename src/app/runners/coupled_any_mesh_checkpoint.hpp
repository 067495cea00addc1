#pragma once
// The checkpoint of a coupled run on any mesh (runners/coupled.cpp; io/checkpoint_file.hpp;
// records in docs/checkpoint-format.md): the fluid solver's and the pumps' records as a fluid run
// writes them, and the valves' (fluid_checkpoint.hpp), the particles, the coupling and its
// injectors and the stall monitor as the filter case writes them (coupled_records.hpp), and how far
// the outputs had got (rows of series.csv and of each monitor, the entries of fields.pvd,
// particles.pvd and contacts.pvd). The case identity names the mesh, the fluid model, zones, pumps
// and monitors, the particle rules of the patches and filters, the models and each injector: a
// restart with another case is refused naming what differs; [time] and [output] may change.

#include <cstdint>
#include <string>
#include <vector>

#include "app/runners/snapshot_output.hpp"
#include "app/setup/coupled_setup.hpp"
#include "coupling/coupled_step.hpp"
#include "coupling/stall_monitor.hpp"
#include "coupling/zone_passage.hpp"
#include "io/checkpoint_file.hpp"
#include "particles/particle_system.hpp"

namespace frazil::app {

// Where the outputs of the run stood at the checkpoint.
struct CoupledAnyMeshProgress {
  std::int64_t step = 0;                         // steps done
  std::int64_t series_rows = 0;                  // rows of series.csv
  std::vector<std::int64_t> monitor_recordings;  // rows of each monitor, in recorder order
  SnapshotOutput::Collections snapshots;
};

// The objects of a running case that carry from one step to the next.
struct CoupledAnyMeshObjects {
  fluid::FluidSolver* fluid = nullptr;
  std::vector<fluid::PumpCurveInlet*> pumps;
  std::vector<fluid::Valve*> valves;
  particles::ParticleSystem* particles = nullptr;
  coupling::CoupledSystem* coupled = nullptr;
  coupling::StallMonitor* stall = nullptr;
  std::vector<coupling::ZonePassage*> passages;  // of the passage monitors, in set-up order
};

// "key = value" lines naming the case (from the set-up, before the run adds its deposit
// monitors to the fluid's).
std::string coupled_any_mesh_identity(const CoupledSetup& setup);

io::CheckpointFile make_coupled_any_mesh_checkpoint(const std::string& identity,
                                                    const CoupledAnyMeshObjects& objects,
                                                    const CoupledAnyMeshProgress& progress);

// Restores every object from `checkpoint` and returns the outputs' progress. InputError naming
// the file for another case (every line of the identity that differs) or a record that is
// missing or has the wrong size.
CoupledAnyMeshProgress restore_coupled_any_mesh_checkpoint(const io::CheckpointFile& checkpoint,
                                                           const std::string& identity,
                                                           const CoupledAnyMeshObjects& objects);

}  // namespace frazil::app
