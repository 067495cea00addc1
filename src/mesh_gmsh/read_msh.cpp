// .msh reader (read_msh.hpp): structure check (msh_precheck.hpp), then Gmsh's reader, then
// model_to_mesh.

#include "mesh_gmsh/read_msh.hpp"

#include <gmsh.h>

#include "core/error.hpp"
#include "mesh_gmsh/load_model.hpp"
#include "mesh_gmsh/model_to_mesh.hpp"
#include "mesh_gmsh/msh_precheck.hpp"
#include "mesh_gmsh/session.hpp"

namespace frazil::mesh_gmsh {

namespace {

// Checks what Gmsh would not: the file exists, is named *.msh (Gmsh picks its reader by
// extension and would run anything else as a .geo script), and its structure is sound
// (msh_precheck.hpp): Gmsh trusts the counts it reads and may abort or loop on a file that
// lies about them, and accepts a file cut inside its last $EndElements.
void check_file(const std::filesystem::path& file) {
  const SourceLocation where{file.string()};
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) {
    throw InputError("mesh file not found (or not a regular file)", where);
  }
  if (file.extension() != ".msh") {
    throw InputError("a Gmsh mesh file must have the extension .msh", where);
  }
  precheck_msh_file(file);
}

}  // namespace

namespace detail {

void open_msh(const std::filesystem::path& file) {
  check_file(file);
  call_gmsh([&] { gmsh::open(file.string()); },
            [&file](const std::string& message) -> void {
              throw InputError("Gmsh cannot read the mesh: " + message,
                               SourceLocation{file.string()});
            });
}

ModelToMeshOptions conversion_options(const std::string& source, const MshReadOptions& options) {
  return {source,        options.groups,  options.fluid_region, options.roles_from_case,
          options.scale, options.unplaced};
}

}  // namespace detail

mesh::Mesh read_msh(const std::filesystem::path& file, const MshReadOptions& options) {
  const SourceLocation where{file.string()};
  detail::check_scale(options.scale, where);
  detail::GmshSession session;
  detail::open_msh(file);
  const detail::ModelToMeshOptions convert = detail::conversion_options(file.string(), options);
  return detail::call_gmsh([&] { return detail::model_to_mesh(convert); },
                           [&where](const std::string& message) -> void {
                             throw InputError("Gmsh cannot read the mesh: " + message, where);
                           });
}

}  // namespace frazil::mesh_gmsh
