// Physical-group naming convention (group_spec.hpp).

#include "mesh_gmsh/group_spec.hpp"

#include <algorithm>
#include <array>
#include <cctype>

namespace frazil::mesh_gmsh {

namespace {

bool starts_with_nocase(std::string_view name, std::string_view prefix) {
  if (name.size() < prefix.size()) return false;
  return std::equal(prefix.begin(), prefix.end(), name.begin(), [](char a, char b) {
    return std::tolower(static_cast<unsigned char>(a)) ==
           std::tolower(static_cast<unsigned char>(b));
  });
}

}  // namespace

std::optional<PatchSpec> conventional_spec(std::string_view name) {
  using mesh::ParticleInteraction;
  using mesh::PatchKind;
  struct Rule {
    std::string_view prefix;
    PatchSpec spec;
  };
  static const std::array<Rule, 5> kRules = {{
      {"inlet", {PatchKind::inlet, ParticleInteraction::escape, ""}},
      {"outlet", {PatchKind::outlet, ParticleInteraction::escape, ""}},
      {"wall", {PatchKind::wall, ParticleInteraction::block, ""}},
      {"symmetry", {PatchKind::symmetry, ParticleInteraction::block, ""}},
      {"filter", {PatchKind::wall, ParticleInteraction::block, "filter"}},
  }};
  for (const Rule& r : kRules) {
    if (starts_with_nocase(name, r.prefix)) return r.spec;
  }
  return std::nullopt;
}

std::optional<PatchSpec> resolve_spec(const GroupMap& mapping, std::string_view name) {
  const auto it = mapping.find(std::string(name));
  if (it != mapping.end()) return it->second;
  return conventional_spec(name);
}

}  // namespace frazil::mesh_gmsh
