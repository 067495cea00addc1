// .geo files meshed at run time (mesh_geo.hpp): checks, Gmsh's parser and mesher with errors
// collected from its log, then model_to_mesh.

#include "mesh_gmsh/mesh_geo.hpp"

#include <gmsh.h>

#include <cctype>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "mesh_gmsh/load_model.hpp"
#include "mesh_gmsh/model_to_mesh.hpp"
#include "mesh_gmsh/session.hpp"

namespace frazil::mesh_gmsh {

namespace {

std::string text(Real value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

void check(const std::filesystem::path& geo, const GeoMeshOptions& options) {
  const SourceLocation where{geo.string()};
  std::error_code ec;
  if (!std::filesystem::is_regular_file(geo, ec)) {
    throw InputError("geometry file not found (or not a regular file)", where);
  }
  if (geo.extension() != ".geo") {
    throw InputError("a Gmsh geometry file must have the extension .geo", where);
  }
  detail::check_scale(options.scale, where);
  if (options.size && !(std::isfinite(*options.size) && *options.size > 0.0)) {
    throw InputError("the element size must be finite and > 0, got " + text(*options.size), where);
  }
  if (options.refine < 0) {
    throw InputError(
        "the number of refinements must be >= 0, got " + std::to_string(options.refine), where);
  }
}

// Gmsh's parser starts its messages with "'FILE', line N: ". Plain string search: std::regex
// trips GCC 12's -Wmaybe-uninitialized under the sanitizers.
struct ParserMessage {
  int line = 0;              // 0 if the message names no line of `geo`
  std::string without_file;  // the message after that prefix (all of it if there is none)
};

ParserMessage parser_message(const std::filesystem::path& geo, const std::string& error) {
  const ParserMessage whole{0, error};
  if (error.empty() || error.front() != '\'') return whole;
  const std::size_t close = error.find('\'', 1);
  const std::string tag = ", line ";
  if (close == std::string::npos || error.compare(close + 1, tag.size(), tag) != 0) return whole;
  const std::size_t digits = close + 1 + tag.size();
  std::size_t end = digits;
  while (end < error.size() && std::isdigit(static_cast<unsigned char>(error[end]))) ++end;
  if (end == digits) return whole;
  std::error_code ec;
  if (!std::filesystem::equivalent(std::filesystem::path(error.substr(1, close - 1)), geo, ec))
    return whole;
  const std::size_t text = error.compare(end, 2, ": ") == 0 ? end + 2 : end;
  return {std::stoi(error.substr(digits, end - digits)), error.substr(text)};
}

// The first error is the cause; the others usually follow from it. The location already names
// the file and line, so the message does not repeat them.
[[noreturn]] void fail(const std::string& what, const std::filesystem::path& geo,
                       const std::vector<std::string>& errors) {
  const ParserMessage first = parser_message(geo, errors.front());
  std::string message = what + ": " + first.without_file;
  if (errors.size() > 1) {
    message += " (and " + std::to_string(errors.size() - 1) + " more Gmsh error(s))";
  }
  throw InputError(message, SourceLocation{geo.string(), first.line});
}

void set_sizes(const GeoMeshOptions& options) {
  if (options.size) {
    const Real h = *options.size / options.scale;  // in the file's units
    gmsh::option::setNumber("Mesh.MeshSizeMin", h);
    gmsh::option::setNumber("Mesh.MeshSizeMax", h);
    gmsh::option::setNumber("Mesh.MeshSizeFromPoints", 0);
    gmsh::option::setNumber("Mesh.MeshSizeFromCurvature", 0);
    gmsh::option::setNumber("Mesh.MeshSizeFactor", 1);
  }
  if (options.quads) gmsh::option::setNumber("Mesh.RecombineAll", 1);
}

}  // namespace

namespace detail {

void mesh_geo_model(const std::filesystem::path& geo, const GeoMeshOptions& options) {
  check(geo, options);
  const SourceLocation where{geo.string()};
  call_gmsh(
      [&] {
        const std::vector<std::string> read = errors_logged_by([&] { gmsh::open(geo.string()); });
        GmshSession::restore_options();
        if (!read.empty()) fail("Gmsh cannot read the geometry", geo, read);
        const int dim = gmsh::model::getDimension();
        if (dim < 2) {
          throw InputError(
              "the geometry has no surface or volume to mesh (its highest dimension is " +
                  std::to_string(dim) + ")",
              where);
        }
        if (options.quads && dim != 2) {
          throw InputError(
              "quads (recombination into quadrangles) applies to 2D geometries; "
              "this one has volumes",
              where);
        }
        set_sizes(options);
        const std::vector<std::string> meshed =
            errors_logged_by([&] { gmsh::model::mesh::generate(dim); });
        if (!meshed.empty()) fail("Gmsh cannot mesh the geometry", geo, meshed);
        for (int i = 0; i < options.refine; ++i) {
          const std::vector<std::string> refined =
              errors_logged_by([] { gmsh::model::mesh::refine(); });
          if (!refined.empty()) fail("Gmsh cannot refine the mesh", geo, refined);
        }
      },
      [&where](const std::string& message) -> void {
        throw InputError("Gmsh failed on the geometry: " + message, where);
      });
}

}  // namespace detail

mesh::Mesh mesh_geo(const std::filesystem::path& geo, const GeoMeshOptions& options) {
  detail::GmshSession session;
  detail::mesh_geo_model(geo, options);
  const detail::ModelToMeshOptions convert = detail::conversion_options(geo.string(), options);
  return detail::call_gmsh([&] { return detail::model_to_mesh(convert); },
                           [&geo](const std::string& message) -> void {
                             throw InputError("Gmsh failed while converting the mesh: " + message,
                                              SourceLocation{geo.string()});
                           });
}

}  // namespace frazil::mesh_gmsh
