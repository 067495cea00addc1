#pragma once
// Reader for a user's Gmsh .msh file: format 4.1 (ASCII or binary) and 2.2 (ASCII), loaded with
// Gmsh's own reader (gmsh::open, quiet) and converted to a frazil mesh (model_to_mesh.hpp).
//
// - The mesh dimension d is the highest dimension that has elements (2 or 3). Supported cells:
//   first-order triangles and quads (2D, in the plane z = 0), tetrahedra, hexahedra, prisms and
//   pyramids (3D). Lower-dimensional elements of other kinds (points) are ignored; any other
//   element type (second order, ...) is an error naming it.
// - The fluid: the elements of the dimension-d physical group named options.fluid_region, or,
//   if that is empty, of the only dimension-d group (all its entities form one region), or of
//   all dimension-d entities if the file has no such group. Several groups and no choice is an
//   error listing them.
// - Dimension d-1 physical groups name the patches (boundary faces) and face zones (internal
//   faces, e.g. a curve inside the surface in 2D or a surface shared by two volumes in 3D),
//   through options.groups or the naming convention of group_spec.hpp.
// - Errors are frazil::InputError naming the file: missing file, no "$MeshFormat" header or an
//   unsupported version, what Gmsh reports for a truncated or inconsistent file (e.g. a node
//   index out of range), an unsupported element type, a boundary face in no physical group
//   (with its element and entity), a group of unknown kind, a patch group with internal faces,
//   a zone group with boundary faces; then the mesh load checks (Mesh::from_csr).

#include <filesystem>
#include <string>

#include "mesh/mesh.hpp"
#include "mesh_gmsh/group_spec.hpp"

namespace frazil::mesh_gmsh {

struct MshReadOptions {
  GroupMap groups;           // explicit physical-group mapping; overrides the convention
  std::string fluid_region;  // dimension-d physical group to take; "" = see above
};

mesh::Mesh read_msh(const std::filesystem::path& file, const MshReadOptions& options = {});

}  // namespace frazil::mesh_gmsh
