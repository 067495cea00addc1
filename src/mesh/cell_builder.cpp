// Face extraction and matching for build_mesh_from_cells (cell_builder.hpp).
//
// Every cell face is listed once per cell with an order-independent key (its sorted point ids);
// sorting the list by key brings the two sides of each internal face together (O(F log F), no
// hashing). The owner is the lower cell id and the face keeps the owner's outward point order,
// so S_f points owner -> neighbour. Local faces of each VTK shape, outward oriented:
//   tetra   (0,2,1) (0,1,3) (1,2,3) (2,0,3)
//   hexa    (0,3,2,1) (4,5,6,7) (0,1,5,4) (1,2,6,5) (2,3,7,6) (3,0,4,7)
//   wedge   (0,1,2) (3,5,4) (0,3,4,1) (1,4,5,2) (2,5,3,0)
//   pyramid (0,3,2,1) (0,1,4) (1,2,4) (2,3,4) (3,0,4)
//   2D      edges (i, i+1) of the counter-clockwise polygon.

#include "mesh/cell_builder.hpp"

#include <algorithm>
#include <array>
#include <limits>
#include <string>

#include "core/error.hpp"

namespace frazil::mesh {

namespace {

using LocalFace = std::array<int, 4>;  // -1 pads triangles

struct Shape {
  int n_points;
  std::vector<LocalFace> faces;
};

const Shape& shape_of(CellType t) {
  static const Shape kTet{4, {{0, 2, 1, -1}, {0, 1, 3, -1}, {1, 2, 3, -1}, {2, 0, 3, -1}}};
  static const Shape kHex{
      8, {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}}};
  static const Shape kWedge{
      6, {{0, 1, 2, -1}, {3, 5, 4, -1}, {0, 3, 4, 1}, {1, 4, 5, 2}, {2, 5, 3, 0}}};
  static const Shape kPyramid{
      5, {{0, 3, 2, 1}, {0, 1, 4, -1}, {1, 2, 4, -1}, {2, 3, 4, -1}, {3, 0, 4, -1}}};
  switch (t) {
    case CellType::tetra:
      return kTet;
    case CellType::hexahedron:
      return kHex;
    case CellType::wedge:
      return kWedge;
    case CellType::pyramid:
      return kPyramid;
    default:
      break;
  }
  throw InputError("mesh builder: cell type " + std::string(cell_type_name(t)) +
                   " is not supported in 3D (tetra, hexahedron, wedge, pyramid)");
}

constexpr Index kPad = std::numeric_limits<Index>::max();

struct Entry {
  std::array<Index, 4> key;
  Index cell;
  Index local;
};

}  // namespace

Mesh build_mesh_from_cells(int dim, std::vector<Vec3> points, const CellList& cells,
                           std::vector<Patch> patches, const BoundaryClassifier& boundary,
                           std::vector<FaceZone> zones, const ZoneClassifier& zone) {
  const Index nc = cells.size();
  // Oriented points of local face `local` of cell c.
  auto face_of = [&](Index c, Index local, std::array<Index, 4>& out) -> int {
    const Index* cp = cells.points.data() + cells.offset[c];
    if (dim == 2) {
      const Index n = cells.offset[c + 1] - cells.offset[c];
      out = {cp[local], cp[(local + 1) % n], kPad, kPad};
      return 2;
    }
    const LocalFace& lf = shape_of(cells.type[c]).faces[static_cast<std::size_t>(local)];
    const int n = lf[3] < 0 ? 3 : 4;
    for (int k = 0; k < 4; ++k) out[k] = k < n ? cp[lf[k]] : kPad;
    return n;
  };

  std::vector<Entry> entries;
  entries.reserve(static_cast<std::size_t>(nc) * (dim == 2 ? 4 : 6));
  for (Index c = 0; c < nc; ++c) {
    const Index n = cells.offset[c + 1] - cells.offset[c];
    Index n_local = n;
    if (dim == 3) {
      const Shape& s = shape_of(cells.type[c]);
      if (n != s.n_points) {
        throw InputError("mesh builder: cell " + std::to_string(c) + " (" +
                         std::string(cell_type_name(cells.type[c])) + ") has " + std::to_string(n) +
                         " points, expected " + std::to_string(s.n_points));
      }
      n_local = static_cast<Index>(s.faces.size());
    } else if (n < 3) {
      throw InputError("mesh builder: cell " + std::to_string(c) + " has " + std::to_string(n) +
                       " points; a polygon needs at least 3");
    }
    for (Index l = 0; l < n_local; ++l) {
      Entry e;
      e.cell = c;
      e.local = l;
      face_of(c, l, e.key);
      std::sort(e.key.begin(), e.key.end());
      entries.push_back(e);
    }
  }
  std::sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) {
    return a.key != b.key ? a.key < b.key : a.cell < b.cell;
  });

  struct Internal {
    Index owner, neighbour, local;
  };
  struct Boundary {
    Index patch, owner, local;
  };
  std::vector<Internal> internal;
  std::vector<Boundary> bnd;
  internal.reserve(entries.size() / 2);
  std::array<Index, 4> fp{};
  for (std::size_t i = 0; i < entries.size();) {
    std::size_t j = i + 1;
    while (j < entries.size() && entries[j].key == entries[i].key) ++j;
    if (j - i > 2) {
      throw InputError("mesh builder: a face of cell " + std::to_string(entries[i].cell) +
                       " is shared by " + std::to_string(j - i) + " cells (non-manifold)");
    }
    if (j - i == 2) {
      internal.push_back({entries[i].cell, entries[i + 1].cell, entries[i].local});
    } else {
      const int n = face_of(entries[i].cell, entries[i].local, fp);
      const Index p = boundary ? boundary(std::span<const Index>(fp.data(), n)) : kInvalidIndex;
      if (p < 0 || p >= static_cast<Index>(patches.size())) {
        std::string pts;
        for (int k = 0; k < n; ++k) {
          if (k > 0) pts.push_back(' ');
          pts.append(std::to_string(fp[k]));
        }
        throw InputError("mesh builder: boundary face (points " + pts + ") of cell " +
                         std::to_string(entries[i].cell) + " is in no patch");
      }
      bnd.push_back({p, entries[i].cell, entries[i].local});
    }
    i = j;
  }
  entries.clear();
  entries.shrink_to_fit();
  std::sort(internal.begin(), internal.end(), [](const Internal& a, const Internal& b) {
    return a.owner != b.owner ? a.owner < b.owner : a.neighbour < b.neighbour;
  });
  std::sort(bnd.begin(), bnd.end(), [](const Boundary& a, const Boundary& b) {
    if (a.patch != b.patch) return a.patch < b.patch;
    return a.owner != b.owner ? a.owner < b.owner : a.local < b.local;
  });

  const std::size_t nf = internal.size() + bnd.size();
  std::vector<Index> offset;
  std::vector<Index> face_point;
  std::vector<Index> owner;
  std::vector<Index> neighbour;
  offset.reserve(nf + 1);
  offset.push_back(0);
  face_point.reserve(nf * (dim == 2 ? 2 : 4));
  owner.reserve(nf);
  neighbour.reserve(internal.size());
  for (auto& z : zones) z.faces.clear();
  for (const Internal& f : internal) {
    const int n = face_of(f.owner, f.local, fp);
    face_point.insert(face_point.end(), fp.begin(), fp.begin() + n);
    offset.push_back(static_cast<Index>(face_point.size()));
    if (zone) {
      const Index z = zone(std::span<const Index>(fp.data(), n));
      if (z >= 0 && z < static_cast<Index>(zones.size())) {
        zones[z].faces.push_back(static_cast<Index>(owner.size()));
      }
    }
    owner.push_back(f.owner);
    neighbour.push_back(f.neighbour);
  }
  for (auto& p : patches) p.size = 0;
  for (const Boundary& f : bnd) {
    const int n = face_of(f.owner, f.local, fp);
    face_point.insert(face_point.end(), fp.begin(), fp.begin() + n);
    offset.push_back(static_cast<Index>(face_point.size()));
    owner.push_back(f.owner);
    ++patches[f.patch].size;
  }
  Index start = static_cast<Index>(internal.size());
  for (auto& p : patches) {
    p.start = start;
    start += p.size;
  }
  return Mesh::from_csr(dim, std::move(points), std::move(offset), std::move(face_point),
                        std::move(owner), std::move(neighbour), std::move(patches),
                        std::move(zones));
}

}  // namespace frazil::mesh
