#include "app/runners/coupled_records.hpp"

#include <bit>
#include <sstream>
#include <utility>

#include <fmt/format.h>

#include "core/error.hpp"
#include "particles/contact/solver.hpp"
#include "particles/forces/body_forces.hpp"
#include "particles/forces/drag_law.hpp"

namespace frazil::app {
namespace {

std::string_view radius_distribution_name(coupling::RadiusDistribution d) {
  return d == coupling::RadiusDistribution::uniform ? "uniform" : "log_normal";
}

std::string_view deposition_method_name(coupling::DepositionMethod m) {
  return m == coupling::DepositionMethod::divided_volume ? "divided_volume" : "centroid";
}

std::string_view buoyancy_name(particles::BuoyancyModel b) {
  return b == particles::BuoyancyModel::archimedes ? "archimedes" : "pressure_gradient";
}

std::vector<Real> flat_vectors(std::span<const Vec3> v) {
  std::vector<Real> out;
  out.reserve(3 * v.size());
  for (const Vec3& x : v) out.insert(out.end(), {x.x(), x.y(), x.z()});
  return out;
}

template <class T>
std::vector<std::int64_t> integers(std::span<const T> v) {
  std::vector<std::int64_t> out;
  out.reserve(v.size());
  for (const T& x : v) out.push_back(static_cast<std::int64_t>(x));
  return out;
}

}  // namespace

void add_entries(io::CheckpointFile& c, const char* times_name, const char* files_name,
                 const PvdEntries& entries) {
  std::vector<Real> times;
  std::string files;
  for (const io::PvdCollection::Entry& e : entries) {
    times.push_back(e.time);
    files += e.file + "\n";
  }
  c.add(times_name, times);
  c.add_text(files_name, files);
}

// --- particles -------------------------------------------------------------------------------

void add_particle_records(io::CheckpointFile& c, const particles::ParticleSystem& parts) {
  const particles::ParticleStore& st = parts.store();
  c.add("particles.position", flat_vectors(st.position()));
  c.add("particles.velocity", flat_vectors(st.velocity()));
  c.add("particles.radius", st.radius());
  c.add("particles.mass", st.mass());
  c.add("particles.porosity", st.porosity());
  c.add("particles.id", integers(st.id()));
  c.add("particles.state", integers(st.state()));
  c.add("particles.next_id", std::vector<std::int64_t>{st.next_id()});

  const particles::ParticleSystem::CarriedState s = parts.carried_state();
  std::vector<std::int64_t> keys;
  std::vector<Real> lambda;
  for (const auto& [key, value] : s.multipliers) {
    keys.push_back(std::bit_cast<std::int64_t>(key));
    lambda.push_back(value);
  }
  c.add("contact.multiplier_keys", keys);
  c.add("contact.multipliers", lambda);
  const particles::contact::ContactForceNetwork& net = s.network;
  std::vector<std::int64_t> ends;
  std::vector<Real> geometry;
  for (Index k = 0; k < net.size(); ++k) {
    ends.insert(ends.end(), {net.id_i[k], net.id_j[k], net.plane[k], net.face[k]});
    for (const Vec3* v : {&net.normal[k], &net.point_a[k], &net.point_b[k]})
      geometry.insert(geometry.end(), {v->x(), v->y(), v->z()});
  }
  c.add("contact.network_ends", ends);
  c.add("contact.network_force", net.force);
  c.add("contact.network_geometry", geometry);
  c.add("particles.contact_force", flat_vectors(s.contact_force));
  c.add("particles.counters",
        std::vector<std::int64_t>{s.total_escaped, s.total_captured, s.steps});
}

void restore_particle_records(const CheckpointRecords& r, particles::ParticleSystem& parts) {
  const std::size_t n = r.c.integers("particles.id").size();
  const std::vector<Index> ids = r.indices<Index>("particles.id", n);
  const std::vector<Vec3> x = r.vectors("particles.position", n);
  const std::vector<Vec3> v = r.vectors("particles.velocity", n);
  const std::vector<Real> radius = r.reals("particles.radius", n);
  const std::vector<Real> mass = r.reals("particles.mass", n);
  const std::vector<Real> porosity = r.reals("particles.porosity", n);
  const std::vector<std::int64_t> state = r.ints("particles.state", n);
  particles::ParticleStore& st = parts.store();
  st.clear();
  st.reserve(static_cast<Index>(n));
  for (std::size_t p = 0; p < n; ++p) {
    if (state[p] < 0 || state[p] > 2)
      throw InputError(fmt::format("checkpoint record 'particles.state' holds {}, not a state "
                                   "(0 free, 1 captured, 2 escaped)",
                                   state[p]),
                       {r.c.source(), 0, 0});
    st.add(x[p], v[p], radius[p], mass[p], porosity[p], ids[p]);
    st.state()[p] = static_cast<particles::ParticleState>(state[p]);
  }
  st.restore_next_id(static_cast<Index>(r.ints("particles.next_id", 1)[0]));

  particles::ParticleSystem::CarriedState s;
  const std::size_t n_keys = r.c.integers("contact.multiplier_keys").size();
  const std::vector<std::int64_t> keys = r.ints("contact.multiplier_keys", n_keys);
  const std::vector<Real> lambda = r.reals("contact.multipliers", n_keys);
  for (std::size_t k = 0; k < n_keys; ++k)
    s.multipliers.emplace_back(std::bit_cast<std::uint64_t>(keys[k]), lambda[k]);
  const std::size_t n_contacts = r.c.reals("contact.network_force").size();
  const std::vector<std::int64_t> ends = r.ints("contact.network_ends", 4 * n_contacts);
  const std::vector<Vec3> geometry = r.vectors("contact.network_geometry", 3 * n_contacts);
  particles::contact::ContactForceNetwork& net = s.network;
  net.force = r.reals("contact.network_force", n_contacts);
  for (std::size_t k = 0; k < n_contacts; ++k) {
    net.id_i.push_back(static_cast<Index>(ends[4 * k]));
    net.id_j.push_back(static_cast<Index>(ends[4 * k + 1]));
    net.plane.push_back(static_cast<Index>(ends[4 * k + 2]));
    net.face.push_back(static_cast<Index>(ends[4 * k + 3]));
    net.normal.push_back(geometry[3 * k]);
    net.point_a.push_back(geometry[3 * k + 1]);
    net.point_b.push_back(geometry[3 * k + 2]);
  }
  s.contact_force =
      r.vectors("particles.contact_force", r.c.reals("particles.contact_force").size() / 3);
  const std::vector<std::int64_t> counters = r.ints("particles.counters", 3);
  s.total_escaped = static_cast<Index>(counters[0]);
  s.total_captured = static_cast<Index>(counters[1]);
  s.steps = static_cast<long>(counters[2]);
  parts.restore(std::move(s));
}

// --- coupling, injection, monitors -----------------------------------------------------------

void add_coupling_records(io::CheckpointFile& c, const coupling::CoupledSystem& sys) {
  const coupling::CoupledSystem::CarriedState s = sys.carried_state();
  c.add("coupling.host_by_id", integers(std::span<const Index>(s.host_by_id)));
  c.add("coupling.drag_impulse_by_id", flat_vectors(s.drag_impulse_by_id));
  c.add("coupling.contact_by_id", integers(std::span<const char>(s.contact_by_id)));
  c.add("coupling.grad_p_total", flat_vectors(s.grad_p_total));
  c.add("coupling.inv_permeability", s.inv_permeability);
  c.add("coupling.forchheimer", s.forchheimer);
  c.add("coupling.owed_impulse", flat_vectors(s.owed_impulse));
  const coupling::ExchangeBalance& b = s.balance;
  c.add("coupling.balance", flat_vectors(std::vector<Vec3>{b.fluid_total, b.particle_total, b.owed,
                                                           b.fluid_step, b.particle_step}));
  c.add("coupling.counters", std::vector<std::int64_t>{s.injected, s.adapter_failures, s.steps});
  // One set of records per injector, injection.<k>.*, in the injectors' order.
  for (std::size_t k = 0; k < s.injectors.size(); ++k) {
    const coupling::Injector::State& i = s.injectors[k];
    c.add_text(fmt::format("injection.{}.random", k), i.random);
    c.add(fmt::format("injection.{}.volumes", k),
          std::vector<Real>{i.budget, i.next_radius, i.ice_volume});
    c.add(fmt::format("injection.{}.counters", k),
          std::vector<std::int64_t>{i.injected, i.deferred});
  }
}

void restore_coupling_records(const CheckpointRecords& r, std::size_t n_cells,
                              coupling::CoupledSystem& sys) {
  coupling::CoupledSystem::CarriedState s;
  const std::size_t n_ids = r.c.integers("coupling.host_by_id").size();
  s.host_by_id = r.indices<Index>("coupling.host_by_id", n_ids);
  s.drag_impulse_by_id = r.vectors("coupling.drag_impulse_by_id", n_ids);
  s.contact_by_id = r.indices<char>("coupling.contact_by_id", n_ids);
  s.grad_p_total = r.vectors("coupling.grad_p_total", n_cells);
  s.inv_permeability = r.reals("coupling.inv_permeability", n_cells);
  s.forchheimer = r.reals("coupling.forchheimer", n_cells);
  s.owed_impulse = r.vectors("coupling.owed_impulse", n_cells);
  const std::vector<Vec3> b = r.vectors("coupling.balance", 5);
  s.balance = {b[0], b[1], b[2], b[3], b[4]};
  const std::vector<std::int64_t> counters = r.ints("coupling.counters", 3);
  s.injected = static_cast<Index>(counters[0]);
  s.adapter_failures = static_cast<Index>(counters[1]);
  s.steps = static_cast<long>(counters[2]);
  for (std::size_t k = 0; r.c.has(fmt::format("injection.{}.random", k)); ++k) {
    coupling::Injector::State i;
    i.random = r.c.text(fmt::format("injection.{}.random", k));
    const std::vector<Real> volumes = r.reals(fmt::format("injection.{}.volumes", k).c_str(), 3);
    i.budget = volumes[0];
    i.next_radius = volumes[1];
    i.ice_volume = volumes[2];
    const std::vector<std::int64_t> counts =
        r.ints(fmt::format("injection.{}.counters", k).c_str(), 2);
    i.injected = static_cast<Index>(counts[0]);
    i.deferred = static_cast<Index>(counts[1]);
    s.injectors.push_back(i);
  }
  try {
    sys.restore(s);
  } catch (const InputError& e) {
    throw InputError(fmt::format("checkpoint: {}", e.message()), {r.c.source(), 0, 0});
  }
}

void add_stall_records(io::CheckpointFile& c, const coupling::StallMonitor& stall) {
  const coupling::StallMonitor::State s = stall.state();
  c.add("stall.counters", std::vector<std::int64_t>{s.fluid_run, s.contact_run, s.growth_run});
  c.add("stall.values",
        std::vector<Real>{s.fluid_first_time, s.contact_first_time, s.previous_residual,
                          s.growth_start_residual, s.growth_start_time});
}

void restore_stall_records(const CheckpointRecords& r, coupling::StallMonitor& stall) {
  const std::vector<std::int64_t> runs = r.ints("stall.counters", 3);
  const std::vector<Real> values = r.reals("stall.values", 5);
  stall.restore({static_cast<int>(runs[0]), static_cast<int>(runs[1]), static_cast<int>(runs[2]),
                 values[0], values[1], values[2], values[3], values[4]});
}

std::string coupled_model_identity(const coupling::CouplingParams& c,
                                   const particles::ParticleSystemConfig& particles) {
  std::string text;
  text += fmt::format("coupling.mode = {}\n", coupling::coupling_mode_name(c.mode));
  text +=
      fmt::format("coupling.interpolation = {}\n", coupling::interpolation_name(c.interpolation));
  text += fmt::format("coupling.closure_solid_fraction = {}\n", c.map_2d_to_3d ? "mapped" : "area");
  text += fmt::format("coupling.dilute_drag = {}\n", coupling::dilute_drag_name(c.dilute_drag));
  text += fmt::format("coupling.deposition = {}, {} points, cap {}, smoothing {}\n",
                      deposition_method_name(c.deposition.method), c.deposition.quadrature_points,
                      c.deposition.alpha_cap, c.deposition.smoothing_bandwidth);
  text += fmt::format("particles.drag = {}\n", particles::drag_law_name(particles.drag));
  text += fmt::format("particles.added_mass = {}\n", particles.added_mass_coefficient);
  text += fmt::format("particles.buoyancy = {}\n", buoyancy_name(particles.buoyancy));
  text += fmt::format("particles.solver = {}\n", particles::contact::solver_name(particles.solver));
  return text;
}

std::string injection_identity(const coupling::InjectionParams& i, const std::string& prefix) {
  std::string text;
  text += fmt::format("{}patch = {}\n", prefix, i.patch);
  text +=
      fmt::format("{}radius_distribution = {}\n", prefix, radius_distribution_name(i.distribution));
  text += fmt::format("{}radii = [{}, {}] m\n", prefix, i.r_min, i.r_max);
  if (i.distribution == coupling::RadiusDistribution::log_normal)
    text += fmt::format("{}log_normal = median {}, sigma {}\n", prefix, i.log_normal_median,
                        i.log_normal_sigma);
  text += fmt::format("{}ice_density = {}\n", prefix, i.ice_density);
  text += fmt::format("{}porosity = {}\n", prefix, i.porosity);
  if (i.mass_flow.empty()) {
    text += fmt::format("{}concentration_ppm = {}\n", prefix, i.concentration_ppm);
  } else {
    text += fmt::format("{}mass_flow = [{}] kg/s at [{}] s\n", prefix, fmt::join(i.mass_flow, ", "),
                        fmt::join(i.mass_flow_time, ", "));
  }
  text += fmt::format("{}seed = {}\n", prefix, i.seed);
  return text;
}

}  // namespace frazil::app
