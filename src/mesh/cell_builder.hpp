#pragma once
// Mesh from a list of cells given by their points (element connectivity, as mesh generators
// and Gmsh produce it): extracts the faces of every cell, matches shared faces, orders them
// OpenFOAM-like (internal faces by owner then neighbour, boundary faces by patch) and calls
// Mesh::from_csr. Cells are triangles, quads or polygons (counter-clockwise) in 2D, and tetra,
// hexahedron, wedge, pyramid in VTK node order (see cell_types.cpp) in 3D.

#include <functional>
#include <initializer_list>
#include <span>
#include <vector>

#include "mesh/mesh.hpp"

namespace frazil::mesh {

// Cells in CSR form: cell c has points points[offset[c] .. offset[c+1]).
struct CellList {
  std::vector<CellType> type;
  std::vector<Index> offset{0};
  std::vector<Index> points;
  void add(CellType t, std::initializer_list<Index> pts) {
    type.push_back(t);
    points.insert(points.end(), pts.begin(), pts.end());
    offset.push_back(static_cast<Index>(points.size()));
  }
  void add(CellType t, std::span<const Index> pts) {
    type.push_back(t);
    points.insert(points.end(), pts.begin(), pts.end());
    offset.push_back(static_cast<Index>(points.size()));
  }
  Index size() const { return static_cast<Index>(type.size()); }
};

// Returns the patch index of a boundary face (its points, outward ordered) or kInvalidIndex.
using BoundaryClassifier = std::function<Index(std::span<const Index> face_points)>;
// Returns the zone index of an internal face or kInvalidIndex for none.
using ZoneClassifier = std::function<Index(std::span<const Index> face_points)>;

// patches: name, kind and interaction are used; start and size are filled in.
// zones: name and role are used; faces are filled in (ascending face ids).
// A boundary face that the classifier puts in no patch, or a face shared by more than two
// cells, is an InputError.
Mesh build_mesh_from_cells(int dim, std::vector<Vec3> points, const CellList& cells,
                           std::vector<Patch> patches, const BoundaryClassifier& boundary,
                           std::vector<FaceZone> zones = {}, const ZoneClassifier& zone = {});

}  // namespace frazil::mesh
