// Particle rules per patch and face zone → planes and mesh faces (particle_boundaries.hpp).

#include "coupling/particle_boundaries.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <numeric>
#include <set>
#include <utility>

#include "core/error.hpp"
#include "coupling/collapse_to_plane.hpp"

namespace frazil::coupling {

namespace {

using particles::PlaneInteraction;

constexpr const char* kWhat = "particle boundaries";

std::string patch_names(const mesh::Mesh& mesh) {
  std::string names;
  for (const mesh::Patch& p : mesh.patches()) names += (names.empty() ? "" : ", ") + p.name;
  return names;
}

std::string zone_names(const mesh::Mesh& mesh) {
  std::string names;
  for (const mesh::FaceZone& z : mesh.face_zones()) names += (names.empty() ? "" : ", ") + z.name;
  return names.empty() ? "none" : names;
}

const mesh::FaceZone* zone_named(const mesh::Mesh& mesh, const std::string& name) {
  for (const mesh::FaceZone& z : mesh.face_zones())
    if (z.name == name) return &z;
  return nullptr;
}

// The rule's faces; InputError if its patch or zone is unknown or empty.
std::vector<Index> rule_faces(const mesh::Mesh& mesh, const ParticleRule& rule) {
  if (rule.zone) {
    const mesh::FaceZone* z = zone_named(mesh, rule.name);
    if (z == nullptr) {
      throw InputError(fmt::format("{}: no face zone named '{}' (face zones: {})", kWhat, rule.name,
                                   zone_names(mesh)));
    }
    if (z->faces.empty())
      throw InputError(fmt::format("{}: zone '{}' has no faces", kWhat, rule.name));
    return z->faces;
  }
  const mesh::Patch* p = mesh.find_patch(rule.name);
  if (p == nullptr) {
    throw InputError(
        fmt::format("{}: no patch named '{}' (patches: {})", kWhat, rule.name, patch_names(mesh)));
  }
  if (p->size == 0) throw InputError(fmt::format("{}: patch '{}' has no faces", kWhat, rule.name));
  std::vector<Index> faces(static_cast<std::size_t>(p->size));
  std::iota(faces.begin(), faces.end(), p->start);
  return faces;
}

void check_rules(const mesh::Mesh& mesh, std::span<const ParticleRule> rules) {
  std::set<std::pair<bool, std::string>> seen;
  for (const ParticleRule& r : rules) {
    const char* kind = r.zone ? "zone" : "patch";
    if (!seen.insert({r.zone, r.name}).second)
      throw InputError(fmt::format("{}: {} '{}' has two rules", kWhat, kind, r.name));
    if (r.zone && r.interaction == PlaneInteraction::escape) {
      throw InputError(fmt::format(
          "{}: zone '{}' cannot let particles escape (an internal surface has no outside)", kWhat,
          r.name));
    }
    if (r.interaction == PlaneInteraction::sieve && !(r.cut_diameter >= 0)) {
      throw InputError(fmt::format("{}: {} '{}': cut diameter must be >= 0, got {}", kWhat, kind,
                                   r.name, r.cut_diameter));
    }
  }
  for (const ParticleRule& r : rules) rule_faces(mesh, r);  // names known, faces present
  std::string missing;
  for (const mesh::Patch& p : mesh.patches())
    if (p.size > 0 && !seen.contains({false, p.name}))
      missing += (missing.empty() ? "" : ", ") + p.name;
  if (!missing.empty())
    throw InputError(fmt::format("{}: no particle rule for patch(es) {}", kWhat, missing));
}

// Plane order: 0 blocking, sticking and sieve patches, 1 zones, 2 escape patches.
int plane_group(const ParticleRule& r) {
  if (r.zone) return 1;
  return r.interaction == PlaneInteraction::escape ? 2 : 0;
}

}  // namespace

ParticleBoundaries build_particle_boundaries(const mesh::Mesh& mesh,
                                             std::span<const ParticleRule> rules,
                                             bool collapse_planes) {
  check_rules(mesh, rules);
  const Real tol = collapse_tolerance(mesh);
  std::vector<std::vector<Index>> faces;
  std::vector<std::optional<particles::Plane>> planes;
  for (const ParticleRule& r : rules) {
    faces.push_back(rule_faces(mesh, r));
    std::optional<particles::Plane> plane;
    if (collapse_planes && !r.zone) {
      plane = patch_as_plane(mesh, *mesh.find_patch(r.name), tol);
    } else if (collapse_planes && r.particles_side) {
      plane = zone_as_plane(mesh, faces.back(), *r.particles_side, tol);
    }
    if (plane) {
      plane->interaction = r.interaction;
      plane->cut_diameter = r.cut_diameter;
      plane->name = r.name;
    }
    planes.push_back(std::move(plane));
  }

  ParticleBoundaries out;
  out.parts.resize(rules.size());
  for (std::size_t i = 0; i < rules.size(); ++i) out.parts[i].name = rules[i].name;
  for (int group = 0; group < 3; ++group) {
    for (std::size_t i = 0; i < rules.size(); ++i) {
      if (!planes[i] || plane_group(rules[i]) != group) continue;
      out.parts[i].planes.push_back(static_cast<Index>(out.planes.size()));
      out.planes.push_back(*planes[i]);
    }
  }
  std::vector<BoundaryFaceSet> sets;
  for (std::size_t i = 0; i < rules.size(); ++i) {
    if (planes[i]) continue;
    out.parts[i].faces = faces[i];
    sets.push_back({std::move(faces[i]), rules[i].interaction, rules[i].cut_diameter});
  }
  if (!sets.empty()) out.faces = std::make_unique<MeshBoundaryFaces>(mesh, sets);
  return out;
}

void set_sieve_cut_diameter(ParticleBoundaries& b, std::vector<particles::Plane>& planes,
                            const std::string& rule, Real cut) {
  const auto part = std::find_if(b.parts.begin(), b.parts.end(),
                                 [&](const ParticleBoundaryPart& p) { return p.name == rule; });
  if (part == b.parts.end()) throw InputError(fmt::format("particles: no rule named '{}'", rule));
  for (const Index k : part->planes) {
    particles::Plane& plane = planes.at(static_cast<std::size_t>(k));
    if (plane.interaction != particles::PlaneInteraction::sieve)
      throw InputError(fmt::format("particles: '{}' is not a sieve", rule));
    plane.cut_diameter = cut;
  }
  if (!part->faces.empty()) b.faces->set_cut_diameter(part->faces, cut);
}

}  // namespace frazil::coupling
