#pragma once
// What a Gmsh physical group of dimension d-1 becomes in a frazil mesh: a boundary patch (with
// a kind and a particle interaction) or a face zone of internal faces (with a role).
//
// Naming convention, used when the caller gives no explicit mapping for a group (the case file
// will later give one): the group name, compared case-insensitively by its start,
//   inlet...    -> patch, kind inlet,    particles escape
//   outlet...   -> patch, kind outlet,   particles escape
//   wall...     -> patch, kind wall,     particles block
//   symmetry... -> patch, kind symmetry, particles block (reflected)
//   filter...   -> face zone, role "filter" (must be made of internal faces)
// Any other name has no conventional meaning: reading a file that uses such a group for
// boundary or internal faces is an InputError unless the caller maps it.

#include <map>
#include <optional>
#include <string>
#include <string_view>

#include "mesh/mesh.hpp"

namespace frazil::mesh_gmsh {

struct PatchSpec {
  mesh::PatchKind kind = mesh::PatchKind::wall;
  mesh::ParticleInteraction interaction = mesh::ParticleInteraction::block;
  // Non-empty: the group is a face zone of internal faces with this role (kind and interaction
  // are then unused).
  std::string zone_role;
  bool is_zone() const { return !zone_role.empty(); }
};

// Explicit mapping physical-group name -> spec; it overrides the naming convention.
using GroupMap = std::map<std::string, PatchSpec>;

// The spec the naming convention gives `name`, or nullopt if the name is not conventional.
std::optional<PatchSpec> conventional_spec(std::string_view name);

// The mapping's entry for `name` if there is one, else the convention's.
std::optional<PatchSpec> resolve_spec(const GroupMap& mapping, std::string_view name);

}  // namespace frazil::mesh_gmsh
