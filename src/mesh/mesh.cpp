// Mesh construction from raw face topology: input validation, cell->face and cell->cell CSR,
// then the geometry, cell classification and load checks of the other mesh/*.cpp files.
// Topology checks follow OpenFOAM's checkMesh (topology part): point and cell indices in range,
// faces of valid size without repeated points, patches tiling the boundary faces, no unused
// points, zones made of internal faces.

#include "mesh/mesh.hpp"

#include <algorithm>
#include <numeric>
#include <string>

#include "core/error.hpp"

namespace frazil::mesh {

namespace {

[[noreturn]] void fail(const std::string& what) {
  throw InputError("mesh: " + what);
}

}  // namespace

std::string_view cell_type_name(CellType type) {
  switch (type) {
    case CellType::triangle:
      return "triangle";
    case CellType::polygon:
      return "polygon";
    case CellType::quad:
      return "quad";
    case CellType::tetra:
      return "tetra";
    case CellType::hexahedron:
      return "hexahedron";
    case CellType::wedge:
      return "prism";
    case CellType::pyramid:
      return "pyramid";
    case CellType::polyhedron:
      return "polyhedron";
  }
  return "unknown";
}

std::string_view patch_kind_name(PatchKind kind) {
  switch (kind) {
    case PatchKind::inlet:
      return "inlet";
    case PatchKind::outlet:
      return "outlet";
    case PatchKind::wall:
      return "wall";
    case PatchKind::symmetry:
      return "symmetry";
  }
  return "unknown";
}

std::string_view interaction_name(ParticleInteraction interaction) {
  switch (interaction) {
    case ParticleInteraction::block:
      return "block";
    case ParticleInteraction::escape:
      return "escape";
    case ParticleInteraction::stick:
      return "stick";
  }
  return "unknown";
}

Index Mesh::patch_of_face(Index f) const {
  if (f < n_internal_faces()) return kInvalidIndex;
  return face_patch_[f - n_internal_faces()];
}

const Patch* Mesh::find_patch(std::string_view name) const {
  for (const Patch& p : patches_) {
    if (p.name == name) return &p;
  }
  return nullptr;
}

const FaceZone* Mesh::find_zone(std::string_view role) const {
  for (const FaceZone& z : zones_) {
    if (z.role == role) return &z;
  }
  return nullptr;
}

Mesh Mesh::from_topology(int dim, std::vector<Vec3> points, std::vector<std::vector<Index>> faces,
                         std::vector<Index> owner, std::vector<Index> neighbour,
                         std::vector<Patch> patches, std::vector<FaceZone> zones) {
  std::vector<Index> offset(faces.size() + 1, 0);
  std::size_t total = 0;
  for (std::size_t f = 0; f < faces.size(); ++f) {
    total += faces[f].size();
    offset[f + 1] = static_cast<Index>(total);
  }
  std::vector<Index> flat;
  flat.reserve(total);
  for (const auto& face : faces) flat.insert(flat.end(), face.begin(), face.end());
  faces.clear();
  return from_csr(dim, std::move(points), std::move(offset), std::move(flat), std::move(owner),
                  std::move(neighbour), std::move(patches), std::move(zones));
}

Mesh Mesh::from_csr(int dim, std::vector<Vec3> points, std::vector<Index> face_offset,
                    std::vector<Index> face_point, std::vector<Index> owner,
                    std::vector<Index> neighbour, std::vector<Patch> patches,
                    std::vector<FaceZone> zones) {
  if (dim != 2 && dim != 3) fail("dimension must be 2 or 3, got " + std::to_string(dim));
  Mesh m;
  m.dim_ = dim;
  m.points_ = std::move(points);
  m.face_offset_ = std::move(face_offset);
  m.face_point_ = std::move(face_point);
  m.owner_ = std::move(owner);
  m.neighbour_ = std::move(neighbour);
  m.patches_ = std::move(patches);
  m.zones_ = std::move(zones);
  m.check_topology();
  m.build_cell_faces();
  if (dim == 2) {
    m.compute_geometry_2d();
  } else {
    m.compute_geometry_3d();
  }
  m.classify_cells();
  m.check_geometry();
  m.compute_quality();
  return m;
}

void Mesh::check_topology() const {
  const std::size_t nf = owner_.size();
  if (face_offset_.empty() || face_offset_.front() != 0) fail("face offsets must start at 0");
  if (face_offset_.size() != nf + 1) {
    fail("the owner list has " + std::to_string(nf) + " entries but there are " +
         std::to_string(face_offset_.size() - 1) +
         " faces: owner needs one entry per face, boundary faces included");
  }
  if (static_cast<std::size_t>(face_offset_.back()) != face_point_.size()) {
    fail("last face offset does not match the face point list length");
  }
  if (neighbour_.size() > nf) fail("more neighbours than faces");
  if (nf == 0) fail("no faces");
  const Index np = n_points();
  std::vector<char> used(static_cast<std::size_t>(np), 0);
  for (Index f = 0; f < static_cast<Index>(nf); ++f) {
    const Index b = face_offset_[f];
    const Index e = face_offset_[f + 1];
    const Index size = e - b;
    if (dim_ == 2 && size != 2) {
      fail("face " + std::to_string(f) + " has " + std::to_string(size) +
           " points; a 2D face is an edge with 2");
    }
    if (dim_ == 3 && size < 3) {
      fail("face " + std::to_string(f) + " has " + std::to_string(size) +
           " points; a 3D face needs at least 3");
    }
    for (Index k = b; k < e; ++k) {
      const Index p = face_point_[k];
      if (p < 0 || p >= np) {
        fail("face " + std::to_string(f) + " refers to point " + std::to_string(p) +
             ", outside [0, " + std::to_string(np) + ")");
      }
      for (Index j = b; j < k; ++j) {
        if (face_point_[j] == p) {
          fail("face " + std::to_string(f) + " lists point " + std::to_string(p) + " twice");
        }
      }
      used[static_cast<std::size_t>(p)] = 1;
    }
  }
  for (Index p = 0; p < np; ++p) {
    if (!used[static_cast<std::size_t>(p)]) {
      fail("point " + std::to_string(p) + " is unused (belongs to no face)");
    }
  }
  for (Index f = 0; f < static_cast<Index>(nf); ++f) {
    if (owner_[f] < 0) {
      fail("face " + std::to_string(f) + " has an invalid owner " + std::to_string(owner_[f]));
    }
  }
  for (Index f = 0; f < n_internal_faces(); ++f) {
    if (neighbour_[f] < 0) {
      fail("internal face " + std::to_string(f) + " has an invalid neighbour " +
           std::to_string(neighbour_[f]));
    }
    if (neighbour_[f] == owner_[f]) {
      fail("internal face " + std::to_string(f) + " has cell " + std::to_string(owner_[f]) +
           " as both owner and neighbour");
    }
  }
  // Patches must tile [n_internal, n_faces) in order: every boundary face in exactly one patch.
  Index next = n_internal_faces();
  for (std::size_t i = 0; i < patches_.size(); ++i) {
    const Patch& p = patches_[i];
    if (p.size < 0 || p.start != next) {
      if (p.start > next) {
        fail("face " + std::to_string(next) + " is a boundary face in no patch (patch '" + p.name +
             "' starts at face " + std::to_string(p.start) + ")");
      }
      fail("patch '" + p.name + "' [" + std::to_string(p.start) + ", " +
           std::to_string(p.start + p.size) + ") overlaps the previous patch or internal faces " +
           "(expected start " + std::to_string(next) + ")");
    }
    next += p.size;
  }
  if (next < static_cast<Index>(nf)) {
    fail("face " + std::to_string(next) + " is a boundary face in no patch (" +
         std::to_string(static_cast<Index>(nf) - next) + " boundary faces are not covered)");
  }
  if (next > static_cast<Index>(nf)) {
    fail("patches cover faces up to " + std::to_string(next) + " but the mesh has only " +
         std::to_string(nf) + " faces");
  }
  for (const FaceZone& z : zones_) {
    for (Index f : z.faces) {
      if (f < 0 || f >= n_internal_faces()) {
        fail("face zone '" + z.name + "' lists face " + std::to_string(f) +
             ", which is not an internal face");
      }
    }
  }
}

void Mesh::build_cell_faces() {
  const Index nf = n_faces();
  const Index ni = n_internal_faces();
  Index nc = 0;
  for (Index f = 0; f < nf; ++f) nc = std::max(nc, owner_[f] + 1);
  for (Index f = 0; f < ni; ++f) nc = std::max(nc, neighbour_[f] + 1);

  std::vector<Index> count(static_cast<std::size_t>(nc) + 1, 0);
  std::vector<Index> count_nb(static_cast<std::size_t>(nc) + 1, 0);
  for (Index f = 0; f < nf; ++f) ++count[owner_[f] + 1];
  for (Index f = 0; f < ni; ++f) {
    ++count[neighbour_[f] + 1];
    ++count_nb[owner_[f] + 1];
    ++count_nb[neighbour_[f] + 1];
  }
  const Index min_faces = dim_ == 2 ? 3 : 4;
  for (Index c = 0; c < nc; ++c) {
    if (count[c + 1] < min_faces) {
      fail("cell " + std::to_string(c) + " has " + std::to_string(count[c + 1]) + " faces; a " +
           std::to_string(dim_) + "D cell needs at least " + std::to_string(min_faces) +
           " (open cell or missing faces)");
    }
  }
  std::partial_sum(count.begin(), count.end(), count.begin());
  std::partial_sum(count_nb.begin(), count_nb.end(), count_nb.begin());
  cell_face_offset_ = count;
  cell_cell_offset_ = count_nb;
  cell_face_.assign(static_cast<std::size_t>(count.back()), kInvalidIndex);
  cell_cell_.assign(static_cast<std::size_t>(count_nb.back()), kInvalidIndex);
  // Faces are visited in increasing id, so each cell's list comes out sorted.
  for (Index f = 0; f < nf; ++f) {
    const Index o = owner_[f];
    cell_face_[count[o]++] = f;
    if (f < ni) {
      const Index n = neighbour_[f];
      cell_face_[count[n]++] = f;
      cell_cell_[count_nb[o]++] = n;
      cell_cell_[count_nb[n]++] = o;
    }
  }
  face_patch_.assign(static_cast<std::size_t>(nf - ni), kInvalidIndex);
  for (std::size_t i = 0; i < patches_.size(); ++i) {
    const Patch& p = patches_[i];
    for (Index f = p.start; f < p.start + p.size; ++f) {
      face_patch_[f - ni] = static_cast<Index>(i);
    }
  }
  cell_volume_.assign(static_cast<std::size_t>(nc), 0.0);
  cell_centroid_.assign(static_cast<std::size_t>(nc), Vec3::Zero());
}

}  // namespace frazil::mesh
