// Cell shape classification and cell point lists.
//
// 2D: a polygon with 3 vertices is a triangle, 4 a quad, otherwise a polygon (the vertex loop
// itself is built in geometry_2d.cpp).
// 3D: from the number of faces and their sizes (4 triangles: tetra; 6 quads: hexahedron;
// 2 triangles + 3 quads: wedge/prism; 1 quad + 4 triangles: pyramid; anything else, or a
// standard face count whose points do not connect as that shape: polyhedron). The points of a
// standard shape are listed in VTK node order (vtkTetra, vtkHexahedron, vtkWedge, vtkPyramid
// documentation): the tetra/hexahedron/pyramid base is ordered so that its right-hand normal
// points into the cell, the wedge base (0,1,2) so that it points out of it; top point k sits
// above base point k. Polyhedra list each point once in first-seen order.

#include <algorithm>
#include <array>

#include "mesh/mesh.hpp"

namespace frazil::mesh {

namespace {

// The faces of one cell, each with its points ordered so the normal points out of the cell.
struct LocalCell {
  std::vector<Index> offset;
  std::vector<Index> points;
  std::size_t n_faces() const { return offset.size() - 1; }
  std::span<const Index> face(std::size_t i) const {
    return {points.data() + offset[i], static_cast<std::size_t>(offset[i + 1] - offset[i])};
  }
};

bool contains(std::span<const Index> list, Index p) {
  return std::find(list.begin(), list.end(), p) != list.end();
}

// The point joined to v by an edge of the cell that does not lie in `base`; kInvalidIndex if
// there is none or more than one (then the cell is not the standard shape).
Index edge_partner_off_base(const LocalCell& cell, Index v, std::span<const Index> base) {
  Index found = kInvalidIndex;
  for (std::size_t i = 0; i < cell.n_faces(); ++i) {
    const auto fp = cell.face(i);
    const std::size_t n = fp.size();
    for (std::size_t k = 0; k < n; ++k) {
      if (fp[k] != v) continue;
      for (Index w : {fp[(k + 1) % n], fp[(k + n - 1) % n]}) {
        if (contains(base, w)) continue;
        if (found != kInvalidIndex && found != w) return kInvalidIndex;
        found = w;
      }
    }
  }
  return found;
}

// Fills `out` with the VTK node order for a standard shape; false if the cell is not one.
bool standard_order(const LocalCell& cell, CellType type, std::vector<Index>& out) {
  out.clear();
  std::size_t first_tri = cell.n_faces();
  std::size_t first_quad = cell.n_faces();
  for (std::size_t i = 0; i < cell.n_faces(); ++i) {
    const std::size_t n = cell.face(i).size();
    if (n == 3 && first_tri == cell.n_faces()) first_tri = i;
    if (n == 4 && first_quad == cell.n_faces()) first_quad = i;
  }
  auto add_tops = [&](std::size_t n_base) {
    const std::vector<Index> base(out.begin(), out.end());
    for (std::size_t k = 0; k < n_base; ++k) {
      const Index top = edge_partner_off_base(cell, base[k], base);
      if (top == kInvalidIndex || contains(out, top)) return false;
      out.push_back(top);
    }
    return true;
  };
  switch (type) {
    case CellType::tetra: {
      const auto b = cell.face(first_tri);
      out = {b[0], b[2], b[1]};
      for (std::size_t i = 0; i < cell.n_faces() && out.size() < 4; ++i) {
        for (Index p : cell.face(i)) {
          if (!contains(out, p)) {
            out.push_back(p);
            break;
          }
        }
      }
      return out.size() == 4;
    }
    case CellType::hexahedron: {
      const auto b = cell.face(first_quad);
      out = {b[0], b[3], b[2], b[1]};
      return add_tops(4);
    }
    case CellType::wedge: {
      const auto b = cell.face(first_tri);
      out = {b[0], b[1], b[2]};
      return add_tops(3);
    }
    case CellType::pyramid: {
      const auto b = cell.face(first_quad);
      out = {b[0], b[3], b[2], b[1]};
      Index apex = kInvalidIndex;
      for (std::size_t i = 0; i < cell.n_faces(); ++i) {
        for (Index p : cell.face(i)) {
          if (contains(out, p)) continue;
          if (apex != kInvalidIndex && apex != p) return false;
          apex = p;
        }
      }
      if (apex == kInvalidIndex) return false;
      out.push_back(apex);
      return true;
    }
    default:
      return false;
  }
}

}  // namespace

void Mesh::classify_cells() {
  const Index nc = n_cells();
  cell_type_.resize(static_cast<std::size_t>(nc));
  if (dim_ == 2) {
    for (Index c = 0; c < nc; ++c) {
      const std::size_t n = cell_points(c).size();
      cell_type_[c] = n == 3 ? CellType::triangle : n == 4 ? CellType::quad : CellType::polygon;
    }
    return;
  }
  cell_point_offset_.assign(static_cast<std::size_t>(nc) + 1, 0);
  cell_point_.clear();
  cell_point_.reserve(static_cast<std::size_t>(nc) * 8);
  LocalCell local;
  std::vector<Index> order;
  for (Index c = 0; c < nc; ++c) {
    local.offset.assign(1, 0);
    local.points.clear();
    int n_tri = 0;
    int n_quad = 0;
    for (Index f : cell_faces(c)) {
      const auto fp = face_points(f);
      if (owner_[f] == c) {
        local.points.insert(local.points.end(), fp.begin(), fp.end());
      } else {
        local.points.insert(local.points.end(), fp.rbegin(), fp.rend());
      }
      local.offset.push_back(static_cast<Index>(local.points.size()));
      n_tri += fp.size() == 3 ? 1 : 0;
      n_quad += fp.size() == 4 ? 1 : 0;
    }
    const int n_faces = static_cast<int>(local.n_faces());
    CellType type = CellType::polyhedron;
    if (n_faces == 4 && n_tri == 4) type = CellType::tetra;
    if (n_faces == 6 && n_quad == 6) type = CellType::hexahedron;
    if (n_faces == 5 && n_tri == 2 && n_quad == 3) type = CellType::wedge;
    if (n_faces == 5 && n_tri == 4 && n_quad == 1) type = CellType::pyramid;
    if (type != CellType::polyhedron && !standard_order(local, type, order)) {
      type = CellType::polyhedron;
    }
    if (type == CellType::polyhedron) {
      order.clear();
      for (Index p : local.points) {
        if (!contains(order, p)) order.push_back(p);
      }
    }
    cell_type_[c] = type;
    cell_point_.insert(cell_point_.end(), order.begin(), order.end());
    cell_point_offset_[c + 1] = static_cast<Index>(cell_point_.size());
  }
}

}  // namespace frazil::mesh
