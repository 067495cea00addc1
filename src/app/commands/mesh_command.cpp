// frazil mesh CASE.toml|MESH.msh [--vtk OUT.vtu]
//
// Loads a mesh and prints what a user checks before a run: dimension, cells by type, faces,
// patches (name, kind, face count), zones, total volume and quality figures. A .msh file is
// read with the patch naming convention of mesh_gmsh/group_spec.hpp; a case file builds the
// channel of its [mesh] section (the mesh the filter runner uses).
#include <memory>

#include <fmt/format.h>

#include "app/case_schema.hpp"
#include "app/commands/commands.hpp"
#include "core/config_reader.hpp"
#include "io/vtk_unstructured.hpp"
#include "mesh/describe.hpp"
#include "mesh/mesh.hpp"
#include "mesh_gmsh/read_msh.hpp"

namespace frazil::app {

namespace {

struct MeshOptions {
  std::string input;
  std::string vtk;
};

mesh::Mesh mesh_from_case(const std::string& file) {
  const config::ResolvedConfig cfg = config::read_case_file(case_schema(), file, {});
  mesh::ChannelSpec spec;
  spec.length = cfg.get_real("mesh.length");
  spec.height = cfg.get_real("mesh.height");
  spec.nx = static_cast<Index>(cfg.get_int("mesh.nx"));
  spec.ny = static_cast<Index>(cfg.get_int("mesh.ny"));
  spec.filter_x = cfg.get_real("mesh.filter_x");
  return mesh::make_channel_2d(spec);
}

void describe(const MeshOptions& options, const CommandContext& context) {
  const bool is_msh =
      options.input.size() > 4 && options.input.compare(options.input.size() - 4, 4, ".msh") == 0;
  const mesh::Mesh m = is_msh ? mesh_gmsh::read_msh(options.input) : mesh_from_case(options.input);
  context.out << mesh::describe_mesh(m);
  if (!options.vtk.empty()) {
    io::write_vtu(options.vtk, m);
    context.out << fmt::format("written {}\n", options.vtk);
  }
}

}  // namespace

void add_mesh_command(CLI::App& app, const CommandContext& context) {
  auto options = std::make_shared<MeshOptions>();
  CLI::App* command =
      app.add_subcommand("mesh", "Load a mesh (case file or Gmsh .msh) and describe it");
  command->add_option("input", options->input, "CASE.toml or MESH.msh")->required();
  command->add_option("--vtk", options->vtk, "Also write the mesh as a .vtu file for ParaView");
  command->callback([options, &context] { describe(*options, context); });
}

}  // namespace frazil::app
