#pragma once
// The mesh of a case, from [mesh]: a Gmsh file (.msh; .geo meshed at run time) whose physical
// groups keep the user's names, their roles given by the case, or a built-in generator
// (channel, box, pipe; schema/mesh.cpp). Paths are relative to the case file. A physical group
// that has no face on the fluid (it makes no patch) is a warning of the set-up's summary, and a
// [boundary.<name>] or [zone.<name>] table naming it an error that says so.

#include <string>
#include <vector>

#include "core/resolved_config.hpp"
#include "mesh/mesh.hpp"
#include "mesh_gmsh/read_msh.hpp"

namespace frazil::app {

// The mesh of a case, and the physical groups of its file that made no patch and no zone
// (none of their elements is a face of a fluid cell; empty for a generated mesh).
struct CaseMesh {
  mesh::Mesh mesh;
  std::vector<mesh_gmsh::UnplacedGroup> unplaced;
};

// Throws InputError at the [mesh] key at fault (missing file, unknown extension, a generator
// key that does not apply, a Gmsh problem naming the file).
CaseMesh build_case_mesh(const config::ResolvedConfig& config);
mesh::Mesh build_mesh(const config::ResolvedConfig& config);  // the mesh alone

// The warning for a group that made no patch: "physical group 'spare' (2 elements) has no face
// on a fluid cell: it is no patch and no zone".
std::string unplaced_group_warning(const mesh_gmsh::UnplacedGroup& group);
// For the message of a table naming `name` that the mesh does not have: how the group of that
// name lies, if it is one of `unplaced` ("" otherwise).
std::string unplaced_group_note(const std::vector<mesh_gmsh::UnplacedGroup>& unplaced,
                                const std::string& name);

// One line: "file part.msh (scale 0.001)" or "generator channel 0.1 x 0.025 m, 100 x 25".
std::string mesh_source_text(const config::ResolvedConfig& config);

}  // namespace frazil::app
