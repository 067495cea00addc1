#pragma once
// The records that the checkpoints of coupled runs share (the filter case's,
// coupled_checkpoint.hpp, and those of cases on any mesh, coupled_any_mesh_checkpoint.hpp;
// docs/checkpoint-format.md): the particles (every array of the store, the next id, the
// warm-start multipliers, the last contact network), the coupling's arrays by particle id, the
// owed impulse and the injectors, the stall monitor, the .pvd entries, and the lines of the case
// identity that name the coupling, particle and injection models.

#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "core/error.hpp"
#include "coupling/coupled_step.hpp"
#include "coupling/stall_monitor.hpp"
#include "io/checkpoint_file.hpp"
#include "io/pvd_collection.hpp"
#include "particles/particle_system.hpp"

namespace frazil::app {

using PvdEntries = std::vector<io::PvdCollection::Entry>;

// Reads records, checking each one's size against what the case needs (InputError naming the
// file and the record otherwise).
struct CheckpointRecords {
  const io::CheckpointFile& c;

  InputError wrong_size(std::string_view name, std::size_t got, std::size_t want) const {
    return InputError(
        fmt::format("checkpoint record '{}' has {} values, this case needs {}", name, got, want),
        {c.source(), 0, 0});
  }
  std::vector<Real> reals(const std::string& name, std::size_t want) const {
    std::vector<Real> v = c.reals(name);
    if (v.size() != want) throw wrong_size(name, v.size(), want);
    return v;
  }
  std::vector<std::int64_t> ints(const std::string& name, std::size_t want) const {
    std::vector<std::int64_t> v = c.integers(name);
    if (v.size() != want) throw wrong_size(name, v.size(), want);
    return v;
  }
  std::vector<Vec3> vectors(const std::string& name, std::size_t want) const {
    const std::vector<Real> v = reals(name, 3 * want);
    std::vector<Vec3> out(want);
    for (std::size_t k = 0; k < want; ++k) out[k] = {v[3 * k], v[3 * k + 1], v[3 * k + 2]};
    return out;
  }
  template <class T>
  std::vector<T> indices(const std::string& name, std::size_t want) const {
    const std::vector<std::int64_t> v = ints(name, want);
    return std::vector<T>(v.begin(), v.end());
  }
  // The entries of a .pvd collection (times and one file name a line).
  PvdEntries entries(const char* times_name, const char* files_name) const {
    const std::vector<Real> times = c.reals(times_name);
    std::istringstream files(c.text(files_name));
    PvdEntries out;
    std::string file;
    for (const Real t : times) {
      if (!std::getline(files, file)) throw wrong_size(files_name, out.size(), times.size());
      out.push_back({t, 0, file});
    }
    return out;
  }
};

void add_entries(io::CheckpointFile& c, const char* times_name, const char* files_name,
                 const PvdEntries& entries);

void add_particle_records(io::CheckpointFile& c, const particles::ParticleSystem& parts);
void restore_particle_records(const CheckpointRecords& r, particles::ParticleSystem& parts);
void add_coupling_records(io::CheckpointFile& c, const coupling::CoupledSystem& sys);
void restore_coupling_records(const CheckpointRecords& r, std::size_t n_cells,
                              coupling::CoupledSystem& sys);
void add_stall_records(io::CheckpointFile& c, const coupling::StallMonitor& stall);
void restore_stall_records(const CheckpointRecords& r, coupling::StallMonitor& stall);

// "key = value" lines: coupling.* (mode, interpolation, closures, deposition) and particles.*.
std::string coupled_model_identity(const coupling::CouplingParams& coupling,
                                   const particles::ParticleSystemConfig& particles);
// Lines "<prefix>patch = ...", radii, ice, rate and seed of one injector.
std::string injection_identity(const coupling::InjectionParams& injection,
                               const std::string& prefix);

}  // namespace frazil::app
