#pragma once
// Complete polynomial bases of degree 0-4 in 2D and 3D, in shifted and scaled
// coordinates (method.md §1.2).
//
//   ξ = (x − x_I) / h_I,   p(ξ) = [ξ^α]  for all multi-indices |α| ≤ p,
//   m = C(p + d, d)  (3, 6, 10, 15 in 2D; 4, 10, 20, 35 in 3D for p = 1, 2, 3, 4).
//
// Ordering ("graded, x-major"): by total degree, then by decreasing exponent of ξ,
// then of η. 2D: 1, ξ, η, ξ², ξη, η², ξ³, ξ²η, ξη², η³.
// 3D: 1, ξ, η, ζ, ξ², ξη, ξζ, η², ηζ, ζ², ξ³, ξ²η, ξ²ζ, ξη², ξηζ, ξζ², η³, η²ζ, ηζ², ζ³.
// Degree 4 (2D: ξ⁴, ξ³η, ξ²η², ξη³, η⁴; 3D likewise) serves the Gauss-point gradients of the
// degree-3 fluid reconstruction (fluid/mls_face_reconstruction.hpp, gradient_degree = 4).
//
// The same ordering numbers derivative components everywhere in the module:
// component c is the derivative D^{α_c} where α_c is the exponent of basis function
// c. So component 0 is the value, 1..d the gradient, then the packed Hessian
// (2D: xx, xy, yy; 3D: xx, xy, xz, yy, yz, zz), then third derivatives.
//
// Derivatives are analytic: D^β ξ^α = Π_k α_k!/(α_k − β_k)! ξ_k^(α_k − β_k) (0 unless β ≤ α).
// Degree 0 (the constant basis, Shepard) exists as the last fallback of §1.5.

#include <array>

#include "core/types.hpp"

namespace frazil::mls {

inline constexpr int kMaxDegree = 4;
inline constexpr int kMaxBasisSize = 35;  // C(4 + 3, 3)

// m = C(degree + dim, dim); dim in {2, 3}, degree in [0, 4]. Throws InputError otherwise.
int basis_size(int dim, int degree);

// Number of derivative components of order 0..max_order (= basis_size(dim, max_order)).
inline int n_components(int dim, int max_order) {
  return basis_size(dim, max_order);
}

// Exponents of basis function / derivative component c (c < basis_size(dim, kMaxDegree)).
const std::array<int, 3>& multi_index(int dim, int c);

// Total order |α_c| of component c.
int component_order(int dim, int c);

// Component index of D^(ax, ay, az). Throws InputError if the order exceeds 4 or az ≠ 0 in 2D.
int component_index(int dim, int ax, int ay, int az = 0);

// First component index of the derivatives of the given order (0, 1, 1 + d, ...).
inline int first_component(int dim, int order) {
  return order == 0 ? 0 : basis_size(dim, order - 1);
}

// Values p_i(ξ), i < m. out has room for basis_size(dim, degree) values.
void eval_basis(int dim, int degree, const Vec3& xi, Real* out);

// All derivatives up to max_order: out[c * m + i] = D^{α_c} p_i(ξ) for
// c < n_components(dim, max_order), i < m = basis_size(dim, degree).
void eval_basis_derivatives(int dim, int degree, const Vec3& xi, int max_order, Real* out);

// Cell average of the basis over cell j (method.md §1.7, "averaged basis"):
//   ⟨ξ^α⟩_j = Σ_{β ≤ α} C(α, β) ξ_j^(α − β) μ_β / h^|β|,
// with ξ_j = (x_j − x_I)/h the scaled centroid and μ_β = ⟨(x − x_j)^β⟩_j the central
// moments of cell j in physical units, ordered like the basis (μ_0 = 1, μ_α = 0 for
// |α| = 1 when x_j is the centroid). moments holds basis_size(dim, degree) values.
void eval_averaged_basis(int dim, int degree, const Vec3& xi_j, Real h, const Real* moments,
                         Real* out);

}  // namespace frazil::mls
