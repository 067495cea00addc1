// Mesh-size settings for the Gmsh generators (size_field.hpp).

#include "mesh_gmsh/size_field.hpp"

#include <gmsh.h>

#include <cstdio>

#include "core/error.hpp"

namespace frazil::mesh_gmsh::detail {

void check_sizes(const std::string& what, const SizeSpec& s, bool has_filter) {
  if (!(s.cell_size > 0.0)) {
    throw InputError(what + ": cell_size must be > 0, got " + std::to_string(s.cell_size));
  }
  if (s.filter_cell_size) {
    if (!has_filter) throw InputError(what + ": filter_cell_size needs filter_x");
    if (!(*s.filter_cell_size > 0.0) || *s.filter_cell_size > s.cell_size) {
      throw InputError(
          what + ": filter_cell_size must be in (0, cell_size = " + std::to_string(s.cell_size) +
          "], got " + std::to_string(*s.filter_cell_size));
    }
    if (!(s.refinement_distance > 0.0)) {
      throw InputError(what + ": refinement_distance must be > 0, got " +
                       std::to_string(s.refinement_distance));
    }
  }
}

void apply_sizes(const SizeSpec& s, std::optional<Real> filter_x) {
  gmsh::option::setNumber("Mesh.MeshSizeMax", s.cell_size);
  gmsh::option::setNumber("Mesh.MeshSizeFromPoints", 0);
  gmsh::option::setNumber("Mesh.MeshSizeFromCurvature", 0);
  if (!s.filter_cell_size || !filter_x) return;
  namespace field = gmsh::model::mesh::field;
  const int distance = field::add("MathEval");
  char expression[64];
  std::snprintf(expression, sizeof expression, "Abs(x - (%.17g))", *filter_x);
  field::setString(distance, "F", expression);
  const int threshold = field::add("Threshold");
  field::setNumber(threshold, "InField", distance);
  field::setNumber(threshold, "SizeMin", *s.filter_cell_size);
  field::setNumber(threshold, "SizeMax", s.cell_size);
  field::setNumber(threshold, "DistMin", 0.0);
  field::setNumber(threshold, "DistMax", s.refinement_distance);
  field::setAsBackgroundMesh(threshold);
  gmsh::option::setNumber("Mesh.MeshSizeExtendFromBoundary", 0);
}

}  // namespace frazil::mesh_gmsh::detail
