#pragma once
// Mesh-size settings shared by the Gmsh generators (internal to mesh_gmsh).
//
// Uniform target size h: Mesh.MeshSizeMax = h, sizes from points and curvature off.
// Refinement near the filter (Gmsh manual, "Specifying mesh element sizes", tutorial t10): the
// filter of both generators fills the cross-section at x = x_f, so the distance to it is
// exactly d = |x - x_f| (a MathEval field; a Distance field would sample the filter at points
// and overestimate d on it). A Threshold field on d gives
//   size(d) = h_f for d = 0, linear from h_f to h on 0 < d < d_r, h for d >= d_r,
// set as the background mesh, with sizes extended from the boundary switched off so that the
// field alone decides.

#include <optional>
#include <string>

#include "core/types.hpp"

namespace frazil::mesh_gmsh::detail {

struct SizeSpec {
  Real cell_size;                        // h
  std::optional<Real> filter_cell_size;  // h_f
  Real refinement_distance;              // d_r
};

// Checks the sizes (InputError prefixed by `what`): h > 0, 0 < h_f <= h, d_r > 0.
void check_sizes(const std::string& what, const SizeSpec& s, bool has_filter);

// Applies the size settings to the current model; filter_x: the filter plane, if any.
void apply_sizes(const SizeSpec& s, std::optional<Real> filter_x);

}  // namespace frazil::mesh_gmsh::detail
