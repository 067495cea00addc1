#pragma once
// Cell-averaged gradient from the MLS face reconstruction, for degrees p >= 2 (method.md §1.7,
// §2.1): by the divergence theorem
//
//   <grad phi>_c = (1/V_c) sum_{f of c} |S_f| sum_G w_G phi_f(x_G) n_f,
//   phi_f(x_G) = (phi_L(x_G) + phi_R(x_G)) / 2       internal faces,
//              = phi_b                               Dirichlet boundary faces (pressure fixed),
//              = phi_C(x_G)                          other boundary faces (one-sided polynomial),
//
// with phi_L, phi_R the k-exact reconstructions of MlsFaceReconstruction. This is the finite-
// volume pressure force (1/V) closed-surface integral of p n: exact for polynomials of degree
// <= p, and O(h^(p+1)) on smooth meshes for smooth fields — whereas a point gradient at the
// centroid differs from the cell average by O(h^2) and would cap the momentum balance at second
// order. Fixed-value faces get one value per face (apply's boundary_values), used at all their
// Gauss points and MLS nodes: exact for a constant value along the face (pressure outlets);
// a varying Dirichlet pressure is reproduced to the midpoint rule only. Implements
// GradientOperator, so it replaces the least-squares gradient of the solver
// for p >= 2 (fluid_solver.cpp, ensure_operators). Its reconstruction is built values_only (the
// side values alone: no Gauss-point gradients, no jump rows; mls_face_reconstruction.hpp).
//
// face_jumps gives, per internal face, the face mean of the jump of the two reconstructions,
//   J_f = sum_G w_G [phi_R(x_G) - phi_L(x_G)]     (weights summing to 1),
// the pressure term of the high-order Rhie–Chow variant (method.md §1.11, rhie_chow.hpp):
// O(h^(p+1)) for smooth phi (both sides are k-exact), O(1) for a checkerboard.

#include <span>
#include <vector>

#include "fluid/gradient.hpp"
#include "fluid/mls_face_reconstruction.hpp"

namespace frazil::fluid {

class MlsFaceIntegralGradient final : public GradientOperator {
 public:
  // dirichlet[fb] != 0 marks boundary faces whose value (boundary_values[fb] in apply) is used
  // and joins the MLS stencils. Throws InputError like MlsFaceReconstruction.
  MlsFaceIntegralGradient(const mesh::Mesh& mesh, const MlsReconstructionOptions& options,
                          const std::vector<unsigned char>& dirichlet);
  void apply(std::span<const Real> cell_values, std::span<const Real> boundary_values,
             std::span<Vec3> grad) const override;
  // jump[f] = J_f for the internal faces f < n_internal_faces (jump.size() >= that).
  void face_jumps(std::span<const Real> cell_values, std::span<const Real> boundary_values,
                  std::span<Real> jump) const;
  const MlsFaceReconstruction& reconstruction() const { return rec_; }

 private:
  // [cell values, boundary values at the Dirichlet nodes]: the layout of rec_.
  // Prepared (MlsFaceReconstruction::prepare).
  MlsField columns(std::span<const Real> cell_values, std::span<const Real> boundary_values) const;
  const mesh::Mesh* mesh_;
  std::vector<unsigned char> dirichlet_;
  MlsFaceReconstruction rec_;
};

}  // namespace frazil::fluid
