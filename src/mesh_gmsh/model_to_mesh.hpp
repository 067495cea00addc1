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
//  4. Every dimension d-1 element of a physical group that touches the fluid is hashed by its
//     sorted node tuple -> (group, element, entity). Face extraction and matching is done by
//     mesh::build_mesh_from_cells; its classifiers look each boundary face up in that table
//     (it must be in a patch group) and each internal face (it may be in a zone group, and must
//     not be in a patch group).

#include <string>

#include "mesh/mesh.hpp"
#include "mesh_gmsh/group_spec.hpp"

namespace frazil::mesh_gmsh::detail {

struct ModelToMeshOptions {
  std::string source;        // file name or generator name, for messages
  GroupMap groups;           // overrides the naming convention
  std::string fluid_region;  // dimension-d physical group name, or "" (read_msh.hpp)
};

mesh::Mesh model_to_mesh(const ModelToMeshOptions& options);

}  // namespace frazil::mesh_gmsh::detail
