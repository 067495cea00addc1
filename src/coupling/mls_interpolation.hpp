#pragma once
// Fluid velocity at particle positions by MLS interpolation (method.md §4.3, "MLS shape
// functions evaluated at x_p"; the approximant of §1.1):
//
//   u(x_p) = Σ_{j ∈ S(I)} φ_j(x_p) u_j,      φ^T(x) = p^T(ξ) M^-1(x) B(x)   (§1.1, §1.4)
//
// with S(I) the cell-centre stencil of the host cell I (mls::StencilBuilder: the k nearest
// centroids, k from the §1.6 table, ×1.5 for cells within two layers of the boundary, where
// the k-NN stencil is one-sided), the basis shifted and scaled on x_I (§1.2), and the kernel
// W(x_j − x_p) centred on the particle (the approximant is "moving": one small SPD solve per
// particle, ShapeFunctionEvaluator of src/mls; no second MLS implementation here).
// Reproduces every polynomial of degree ≤ p exactly (hence a quadratic field at the default
// p = 2), and the interpolation error of a smooth field is O(h^(p+1)).
//
// Cached per host cell: the stencil (node ids) and its centroids, gathered contiguously.
// Per particle: the MLS solve (value only, max_derivative = 0) and Σ φ_j u_j.
//
// Values u_j are taken as point values at the centroids (cell_averages = false, default), or
// as cell averages (cell_averages = true: the averaged basis of §1.7 with the cells' central
// moments, the form the fluid's MLS reconstruction uses for order ≥ 2).
//
// Failed solves follow the module's in-place fallback chain (QR, lower degree, nearest node;
// mls_stats.hpp) and are counted (fallbacks()).

#include <atomic>
#include <cstdint>
#include <span>
#include <vector>

#include "core/types.hpp"
#include "mesh/mesh.hpp"
#include "mls/kernel.hpp"
#include "mls/stencil.hpp"

namespace frazil::coupling {

struct MlsInterpolationOptions {
  int degree = 2;              // polynomial degree p, 1..3
  mls::KernelParams kernel{};  // exponential, k_m = 2, kappa = 3 (method.md §1.3)
  Index stencil_size = 0;      // 0: mls::default_stencil_size(dim, degree)
  Real boundary_factor = 1.5;  // stencil size multiplier near the boundary (§1.6)
  bool cell_averages = false;  // u_j are cell averages (averaged basis, §1.7)
  void validate() const;       // InputError naming the field
};

class MlsPointInterpolator {
 public:
  MlsPointInterpolator(const mesh::Mesh& mesh, const MlsInterpolationOptions& options);

  // Σ_j φ_j(x) u_j over the stencil of `host` (x should lie in host). u: one Vec3 per cell.
  // Thread-safe (one evaluator per thread).
  Vec3 at(const Vec3& x, Index host, std::span<const Vec3> u) const;
  // The shape functions φ_j(x) of the stencil of host, same order as stencil(host).
  void shape_functions(const Vec3& x, Index host, std::vector<Real>& phi) const;

  std::span<const Index> stencil(Index host) const { return stencils_[host]; }
  const MlsInterpolationOptions& options() const { return options_; }
  // Evaluations that needed a fallback below the requested degree (nearest node included).
  std::int64_t fallbacks() const { return fallbacks_.load(std::memory_order_relaxed); }

 private:
  std::span<const Vec3> positions(Index host) const {
    return {pos_.data() + stencils_.offsets[host],
            static_cast<std::size_t>(stencils_.offsets[host + 1] - stencils_.offsets[host])};
  }
  std::span<const Real> moments(Index host) const;
  const Real* evaluate(const Vec3& x, Index host) const;  // φ in a thread-local buffer

  const mesh::Mesh* mesh_;
  MlsInterpolationOptions options_;
  mls::Stencils stencils_;
  std::vector<Vec3> pos_;      // stencil centroids, CSR like stencils_.nodes
  std::vector<Real> moments_;  // averaged basis: per stencil entry, stride basis_size
  int moment_stride_ = 0;
  mutable std::atomic<std::int64_t> fallbacks_{0};
};

}  // namespace frazil::coupling
