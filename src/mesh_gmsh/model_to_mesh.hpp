#pragma once
// Conversion of the current Gmsh model (inside a GmshSession) into a frazil::mesh::Mesh
// (internal to mesh_gmsh; used by the generators and by read_msh).
//
// Algorithm:
//  1. Element types present are checked (first-order line, triangle, quad, tetra, hexahedron,
//     prism, pyramid, and points, which are ignored); the dimension d is the highest one with
//     elements and must be 2 or 3.
//  2. The fluid cells are the dimension-d elements of the selected entities (read_msh.hpp);
//     the nodes they use are numbered compactly in increasing Gmsh node tag, so the same mesh
//     stored in different .msh formats gives the same frazil mesh.
//  3. Cells are oriented as frazil expects: 2D polygons counter-clockwise (signed shoelace
//     area > 0); 3D cells with positive Gmsh orientation (the right-hand normal of nodes 0,1,2
//     points towards the remaining nodes, Gmsh manual "Node ordering"), mirrored if not, then
//     put in VTK node order (a Gmsh prism 0..5 is VTK wedge 0,2,1,3,5,4; tetra, hexahedron and
//     pyramid orders agree).
//  4. Every dimension d-1 element of a physical group that touches the fluid (all its nodes are
//     fluid nodes) is hashed by its sorted node tuple -> (group, element, entity).
//     A group none of whose elements touches the fluid makes no patch and no zone; it is listed
//     in options.unplaced when that is given.
//  5. Each such group gets its role from the caller's mapping if that names it; else from the
//     naming convention (group_spec.hpp), or, with roles_from_case, from where its faces lie,
//     counted through a point -> cells index (point_cells.hpp): all on the boundary -> a wall
//     patch, all internal -> a face zone without role, both -> an InputError naming one of each.
//  6. Face extraction and matching is done by mesh::build_mesh_from_cells; its classifiers look
//     each boundary face up in that table (it must be in a patch group) and each internal face
//     (it may be in a zone group, and must not be in a patch group).
// Point coordinates are multiplied by `scale` as they are read.

#include <string>

#include "core/error.hpp"
#include "mesh/mesh.hpp"
#include "mesh_gmsh/group_spec.hpp"
#include "mesh_gmsh/read_msh.hpp"

namespace frazil::mesh_gmsh::detail {

struct ModelToMeshOptions {
  std::string source;            // file name or generator name, for messages
  GroupMap groups;               // overrides the naming convention
  std::string fluid_region;      // dimension-d physical group name, or "" (read_msh.hpp)
  bool roles_from_case = false;  // unmapped groups: role from their faces, not their names
  Real scale = 1.0;              // factor on every coordinate, > 0
  std::vector<UnplacedGroup>* unplaced = nullptr;  // given: the groups that touch no fluid cell
};

mesh::Mesh model_to_mesh(const ModelToMeshOptions& options);

// InputError at `where` unless the coordinate factor is finite and > 0.
void check_scale(Real scale, const SourceLocation& where);

}  // namespace frazil::mesh_gmsh::detail
