// The state CoupledSystem carries from one step to the next, out and back in (coupled_step.hpp,
// CarriedState): what a checkpoint of a coupled run holds besides the fluid and the particles.

#include "coupling/coupled_step.hpp"

#include <string>

#include "core/error.hpp"

namespace frazil::coupling {

CoupledSystem::CarriedState CoupledSystem::carried_state() const {
  CarriedState s;
  s.host_by_id = host_by_id_;
  s.drag_impulse_by_id = j_by_id_;
  s.contact_by_id = contact_by_id_;
  s.grad_p_total = grad_p_total_;
  s.inv_permeability = inv_k_;
  s.forchheimer = forch_;
  s.owed_impulse = exchange_.owed();
  s.balance = exchange_.balance();
  for (const Injector& injector : injectors_) s.injectors.push_back(injector.state());
  s.injected = injected_;
  s.adapter_failures = adapter_failures_;
  s.steps = steps_;
  return s;
}

void CoupledSystem::restore(const CarriedState& s) {
  const auto n_cells = static_cast<std::size_t>(mesh_->n_cells());
  const auto check_size = [](const char* name, std::size_t got, std::size_t want) {
    if (got != want)
      throw InputError("coupling: restored " + std::string(name) + " has " + std::to_string(got) +
                       " values, the mesh needs " + std::to_string(want));
  };
  check_size("grad_p_total", s.grad_p_total.size(), n_cells);
  check_size("inv_permeability", s.inv_permeability.size(), n_cells);
  check_size("forchheimer", s.forchheimer.size(), n_cells);
  check_size("owed_impulse", s.owed_impulse.size(), n_cells);
  const std::size_t by_id = s.host_by_id.size();
  if (s.drag_impulse_by_id.size() != by_id || s.contact_by_id.size() != by_id)
    throw InputError("coupling: restored arrays by particle id differ in size");
  if (s.injectors.size() != injectors_.size())
    throw InputError("coupling: " + std::to_string(s.injectors.size()) +
                     " injector states to restore, but the case has " +
                     std::to_string(injectors_.size()) + " injectors");

  host_by_id_ = s.host_by_id;
  j_by_id_ = s.drag_impulse_by_id;
  contact_by_id_ = s.contact_by_id;
  grad_p_total_ = s.grad_p_total;
  inv_k_ = s.inv_permeability;
  forch_ = s.forchheimer;
  exchange_.restore(s.owed_impulse, s.balance);
  for (std::size_t k = 0; k < injectors_.size(); ++k) injectors_[k].restore(s.injectors[k]);
  injected_ = s.injected;
  adapter_failures_ = s.adapter_failures;
  steps_ = s.steps;
  sync_particle_ids();
  if (static_cast<std::size_t>(ids_.id_capacity()) != host_by_id_.size())
    throw InputError("coupling: restored arrays by particle id do not match the particles' ids");
  interp_.update(fluid_->velocity());
}

}  // namespace frazil::coupling
