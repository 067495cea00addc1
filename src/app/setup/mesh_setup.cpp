#include "app/setup/mesh_setup.hpp"

#include <filesystem>

#include <fmt/format.h>

#include "mesh_gmsh/generate.hpp"
#include "mesh_gmsh/mesh_geo.hpp"
#include "mesh_gmsh/read_msh.hpp"

namespace frazil::app {
namespace {

namespace fs = std::filesystem;

fs::path case_relative(const config::ResolvedConfig& cfg, const std::string& file) {
  const fs::path path(file);
  if (path.is_absolute()) return path;
  return fs::path(cfg.source_name()).parent_path() / path;
}

mesh::Mesh mesh_from_file(const config::ResolvedConfig& cfg,
                          std::vector<mesh_gmsh::UnplacedGroup>& unplaced) {
  const std::string& file = cfg.get_string("mesh.file");
  const fs::path path = case_relative(cfg, file);
  std::error_code ec;
  if (!fs::is_regular_file(path, ec))
    throw cfg.error_at("mesh.file", fmt::format("no such file: {}", path.string()));
  const std::string extension = path.extension().string();
  mesh_gmsh::GeoMeshOptions options;
  options.roles_from_case = true;  // any group name; [boundary.<name>] and [zone.<name>] say
  options.scale = cfg.get_real("mesh.scale");
  options.unplaced = &unplaced;
  if (extension == ".msh") return mesh_gmsh::read_msh(path, options);
  if (extension == ".geo") {
    if (cfg.has("mesh.size")) options.size = cfg.get_real("mesh.size");
    options.refine = static_cast<int>(cfg.get_int("mesh.refine"));
    return mesh_gmsh::mesh_geo(path, options);
  }
  throw cfg.error_at("mesh.file",
                     fmt::format("'{}' is neither a Gmsh mesh (.msh) nor a geometry (.geo)", file));
}

mesh::Mesh generated_mesh(const config::ResolvedConfig& cfg) {
  const std::string& generator = cfg.get_string("mesh.generator");
  const Real length = cfg.get_real("mesh.length");
  std::optional<Real> filter_x;
  if (cfg.has("mesh.filter_x")) filter_x = cfg.get_real("mesh.filter_x");
  if (generator == "channel") {
    mesh::ChannelSpec spec{length, cfg.get_real("mesh.height"),
                           static_cast<Index>(cfg.get_int("mesh.nx")),
                           static_cast<Index>(cfg.get_int("mesh.ny"))};
    spec.triangles = cfg.get_bool("mesh.simplices");
    spec.filter_x = filter_x;
    return mesh::make_channel_2d(spec);
  }
  if (generator == "box") {
    mesh::BoxSpec spec{
        Vec3(0, 0, 0), Vec3(length, cfg.get_real("mesh.height"), cfg.get_real("mesh.width")),
        static_cast<Index>(cfg.get_int("mesh.nx")), static_cast<Index>(cfg.get_int("mesh.ny")),
        static_cast<Index>(cfg.get_int("mesh.nz"))};
    spec.tetrahedra = cfg.get_bool("mesh.simplices");
    spec.filter_x = filter_x;
    return mesh::make_box_3d(spec);
  }
  mesh_gmsh::GmshPipeSpec spec;
  spec.diameter = cfg.get_real("mesh.diameter");
  spec.length = length;
  spec.cell_size = cfg.has("mesh.size") ? cfg.get_real("mesh.size") : spec.diameter / 8;
  spec.filter_x = filter_x;
  return mesh_gmsh::make_gmsh_pipe_3d(spec);
}

}  // namespace

CaseMesh build_case_mesh(const config::ResolvedConfig& cfg) {
  if (cfg.has("mesh.file")) {
    if (cfg.entry("mesh.generator").origin != config::Origin::default_value)
      throw cfg.error_at("mesh.generator", "give either mesh.file or mesh.generator, not both");
    std::vector<mesh_gmsh::UnplacedGroup> unplaced;
    mesh::Mesh mesh = mesh_from_file(cfg, unplaced);
    return {std::move(mesh), std::move(unplaced)};
  }
  return {generated_mesh(cfg), {}};
}

mesh::Mesh build_mesh(const config::ResolvedConfig& cfg) {
  return build_case_mesh(cfg).mesh;
}

std::string unplaced_group_warning(const mesh_gmsh::UnplacedGroup& group) {
  return fmt::format(
      "physical group '{}' ({} element{}) has no face on a fluid cell: it is no patch and no zone",
      group.name, group.elements, group.elements == 1 ? "" : "s");
}

std::string unplaced_group_note(const std::vector<mesh_gmsh::UnplacedGroup>& unplaced,
                                const std::string& name) {
  for (const mesh_gmsh::UnplacedGroup& g : unplaced) {
    if (g.name != name) continue;
    return fmt::format(
        ": the mesh file's physical group '{}' has {} element{} and none is a face of a fluid cell "
        "(0 faces); put the group on the fluid's faces or remove the table",
        name, g.elements, g.elements == 1 ? "" : "s");
  }
  return "";
}

std::string mesh_source_text(const config::ResolvedConfig& cfg) {
  if (cfg.has("mesh.file"))
    return fmt::format("file {} (scale {})", cfg.get_string("mesh.file"),
                       cfg.get_real("mesh.scale"));
  return fmt::format("generator {}", cfg.get_string("mesh.generator"));
}

}  // namespace frazil::app
