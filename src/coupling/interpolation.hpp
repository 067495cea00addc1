#pragma once
// Fluid velocity at particle positions (method.md §4.3).
//
//   taylor     (default): first-order Taylor expansion from the host cell,
//              u(x_p) = u_I + (grad u)_I (x_p - x_I),
//              with the cell gradient from a weighted least-squares fit over the face
//              neighbours (weights 1/|d|^2; Jasak 1996 §3.3, the gradient the FV solver
//              uses for its linear reconstruction), extended to the neighbours' neighbours
//              where the face neighbours do not span the space (corner triangles).
//              Exact for linear fields.
//   mls        MLS interpolation u(x_p) = sum_j phi_j(x_p) u_j over a cell-centre stencil of
//              the host cell, phi the shape functions of src/mls (degree 2 by default: exact
//              for quadratic fields, error O(h^3)); mls_interpolation.hpp.
//   host_cell  zeroth order (the host cell's value): the baseline of the tests.
// Measured error orders and cost per particle: docs/performance/coupling.md and
// tests/unit/coupling/test_coupling_interpolation.cpp.
// The pressure gradient at the particle is the fluid solver's cell gradient of the host.
// The fluid solver does not expose its velocity gradients, so they are recomputed here
// (an adapter; see the module README / the coupling report).

#include <memory>
#include <span>
#include <string_view>
#include <vector>

#include "core/types.hpp"
#include "coupling/mls_interpolation.hpp"
#include "fluid/fields.hpp"
#include "mesh/mesh.hpp"

namespace frazil::coupling {

enum class InterpolationKind { taylor, mls, host_cell };
InterpolationKind interpolation_from_name(std::string_view name);  // InputError if unknown
std::string_view interpolation_name(InterpolationKind kind);

class VelocityInterpolator {
 public:
  VelocityInterpolator(const mesh::Mesh& mesh, InterpolationKind kind,
                       const MlsInterpolationOptions& mls = {});
  // Stores u and recomputes its cell gradients (call after each fluid solve).
  void update(const fluid::VectorField& u);
  // u at x, host the cell containing x.
  Vec3 at(const Vec3& x, Index host) const;
  // Row i = grad of component i in cell c.
  const Mat3& gradient(Index c) const { return grad_[static_cast<std::size_t>(c)]; }
  Vec3 cell_value(Index c) const { return u_[static_cast<std::size_t>(c)]; }
  InterpolationKind kind() const { return kind_; }
  // The MLS interpolator (kind mls only, else nullptr).
  const MlsPointInterpolator* mls() const { return mls_.get(); }

 private:
  const mesh::Mesh* mesh_;
  InterpolationKind kind_;
  std::vector<Mat3> inv_moment_;                 // (sum w d d^T)^-1 per cell
  std::vector<Index> stencil_offset_, stencil_;  // CSR: face neighbours (2-ring if needed)
  std::vector<Vec3> u_;
  std::vector<Mat3> grad_;
  std::unique_ptr<MlsPointInterpolator> mls_;
};

}  // namespace frazil::coupling
