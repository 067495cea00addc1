#pragma once
// What the mesh's patches and face zones do to the particles, and the boundaries that carry it
// out (docs/notes/coupled-any-mesh.md): one rule per patch (every boundary patch with faces
// needs one) and per face zone that acts on the particles. A rule's faces become an analytic
// plane where that is exact (collapse_to_plane.hpp), otherwise faces of a MeshBoundaryFaces.
//
// Planes are listed in this order: blocking, sticking and sieve patches, then zones, then escape
// patches, each group in rule order. The built-in channel (mesh::make_channel_2d with a filter)
// with its rules in patch order plus the zone thus gives the paper's planes in the order the
// filter case lists them: bottom, top, filter, inlet, outlet.
// Errors (InputError naming the patch or zone): an unknown name, a patch or zone without faces,
// a name given twice, a zone that would let particles escape (a zone has no outside), a
// negative cut diameter, and boundary patches left without a rule (all listed).

#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/types.hpp"
#include "coupling/mesh_boundary_faces.hpp"
#include "mesh/mesh.hpp"
#include "particles/boundary.hpp"

namespace frazil::coupling {

struct ParticleRule {  // what one patch or face zone does to the particles
  std::string name;    // patch name, or face zone name (mesh::FaceZone::name)
  bool zone = false;
  particles::PlaneInteraction interaction = particles::PlaneInteraction::block;
  Real cut_diameter = 0;               // sieve, m
  std::optional<Vec3> particles_side;  // zones: a point on the particles' (upstream) side
};

struct ParticleBoundaryPart {
  std::string name;
  std::vector<Index> planes;  // indices in ParticleBoundaries::planes
  std::vector<Index> faces;   // mesh face ids held by ParticleBoundaries::faces
};

struct ParticleBoundaries {
  std::vector<particles::Plane> planes;      // collapsed, named as their rule
  std::unique_ptr<MeshBoundaryFaces> faces;  // the faces not collapsed (null if none)
  std::vector<ParticleBoundaryPart> parts;   // per rule, in rule order
};

// A sieve rule's cut diameter changed during the run, on its planes (in `planes`, the particle
// system's copy of b.planes) and faces: a by-pass valve's zone stops every particle while shut
// (cut 0) and none while open (cut infinite). InputError for a name that is no sieve rule.
void set_sieve_cut_diameter(ParticleBoundaries& b, std::vector<particles::Plane>& planes,
                            const std::string& rule, Real cut);

// collapse_planes = false keeps every rule as faces.
ParticleBoundaries build_particle_boundaries(const mesh::Mesh& mesh,
                                             std::span<const ParticleRule> rules,
                                             bool collapse_planes = true);

}  // namespace frazil::coupling
