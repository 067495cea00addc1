#pragma once
// Reader for a user's Gmsh .msh file: format 4.1 or 2.2, ASCII or binary, checked for a sound
// structure (msh_precheck.hpp), loaded with Gmsh's own reader (gmsh::open, quiet) and converted
// to a frazil mesh (model_to_mesh.hpp).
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
//   faces, e.g. a curve inside the surface in 2D or a surface shared by two volumes in 3D).
//   A group's role comes from options.groups if it names the group; else, by default, from the
//   naming convention of group_spec.hpp (other names are errors); or, with roles_from_case,
//   from its faces, whatever its name: all on the boundary -> a patch of kind wall, particles
//   block; all internal -> a face zone with role "" (the case file then sets the real boundary
//   condition or role by the group's name). Boundary and internal faces are told apart by
//   counting the fluid cells that have all the nodes of each face element (point_cells.hpp),
//   the same for .msh 2.2 and 4.1. Every boundary face must be in some group. A group none of
//   whose elements is a face of a fluid cell makes neither; options.unplaced lists it.
// - options.scale multiplies every coordinate (1e-3 for a mesh drawn in mm).
// - Errors are frazil::InputError naming the file: missing file, no "$MeshFormat" header or an
//   unsupported version, a truncated or inconsistent file (msh_precheck.hpp: counts that do not
//   match the data, a node index out of range, an unknown element type; with the line and
//   column, or the byte offset in a binary file), what Gmsh reports, an unsupported element type, a
//   boundary face in no physical group (with its element and entity), a group of unknown kind, a
//   patch group with internal faces, a zone group with boundary faces, with roles_from_case a group
//   with both (naming one face of each), a scale that is not finite and > 0; then the mesh load
//   checks (Mesh::from_csr).

#include <filesystem>
#include <string>
#include <vector>

#include "mesh/mesh.hpp"
#include "mesh_gmsh/group_spec.hpp"

namespace frazil::mesh_gmsh {

// A dimension d-1 physical group none of whose elements is a face of a fluid cell (it lies on
// a curve or surface apart from the fluid, or in another region): it makes no patch and no zone.
struct UnplacedGroup {
  std::string name;
  std::size_t elements = 0;  // its elements of dimension d-1
};

struct MshReadOptions {
  GroupMap groups;               // explicit physical-group mapping; overrides the others
  std::string fluid_region;      // dimension-d physical group to take; "" = see above
  bool roles_from_case = false;  // any group name; the role follows from the faces (above)
  Real scale = 1.0;              // factor on every coordinate, finite and > 0
  // Given: filled with the groups that make no patch or zone (UnplacedGroup), in file order.
  std::vector<UnplacedGroup>* unplaced = nullptr;
};

mesh::Mesh read_msh(const std::filesystem::path& file, const MshReadOptions& options = {});

}  // namespace frazil::mesh_gmsh
