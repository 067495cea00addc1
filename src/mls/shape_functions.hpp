#pragma once
// MLS shape functions and their derivatives at one evaluation point
// (method.md §1.1, §1.4, §1.5; Belytschko et al. 1996 for the γ recursion).
//
//   M(x) = Σ_j W_j(x) p_j p_j^T,   p_j = p(ξ_j)  (or the cell average ⟨p⟩_j, §1.7)
//   M γ     = p(ξ)                                  N_j     = γ^T p_j W_j
//   M γ,k   = p,k − M,k γ                           N_j,k   = γ,k^T p_j W_j + γ^T p_j W_j,k
//   M γ,kl  = p,kl − M,k γ,l − M,l γ,k − M,kl γ     N_j,kl  = γ,kl^T p_j W_j + γ,k^T p_j W_j,l
//                                                            + γ,l^T p_j W_j,k + γ^T p_j W_j,kl
// ("full" derivatives, the derivatives of û). "Diffuse" derivatives drop W,k:
// M γ,α = D^α p, N_j,α = γ,α^T p_j W_j. Third derivatives are always diffuse
// (method.md §1.4: sufficient for the cubic Taylor terms). Both reproduce every
// polynomial of degree ≤ p and its derivatives exactly.
//
// Everything is computed in scaled coordinates ξ = (x − x_I)/h, h = max_j |x_j − x_I|
// (so the kernel support is d_m = k_m in ξ units), and derivatives are returned in
// physical units (factor h^−|α|). One factorisation of M per point serves all
// right-hand sides: Cholesky, rejected when rcond < rcond_min or a pivot
// ≤ pivot_rel_min·trace(M); then column-pivoted QR of W^(1/2) P^T used through the
// semi-normal equations M = Π R^T R Π^T, rejected when (R_min/R_max)² < rcond_min.
//
// Output layout: coefficient(c, j) multiplies the value at node j to give the
// derivative component c at x, with components numbered like the basis
// (polynomial_basis.hpp): 0 value, 1..d gradient, then packed Hessian, then third.
//
// Usage (one evaluator per thread; buffers are reused, no allocation once warm):
//   ShapeOptions opt;  opt.dim = 2;  opt.degree = 2;  opt.max_derivative = 2;
//   ShapeFunctionEvaluator ev(opt);
//   MlsStats stats;
//   ev.compute_robust(stencil_points, x_owner, x, stats);
//   for (int j = 0; j < ev.n_nodes(); ++j) dudx += ev.coefficient(1, j) * u[j];

#include <span>
#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/QR>

#include "core/types.hpp"
#include "mls/kernel.hpp"
#include "mls/mls_stats.hpp"
#include "mls/polynomial_basis.hpp"

namespace frazil::mls {

class TensorProductKernel;

enum class DerivativeMode { full, diffuse };

struct ShapeOptions {
  int dim = 2;             // 2 or 3
  int degree = 1;          // p = 1..4 (0 = Shepard, the last fallback)
  int max_derivative = 1;  // highest derivative order computed, 0..3 (3 is always diffuse)
  DerivativeMode mode = DerivativeMode::full;
  KernelParams kernel;
  Real rcond_min = 1e-10;      // reject a factorisation below this reciprocal condition
  Real pivot_rel_min = 1e-12;  // reject Cholesky if a pivot ≤ this × trace(M)
};

// Throws InputError naming the offending field.
void validate(const ShapeOptions& options);

enum class SolveStatus { cholesky, qr, singular };

class ShapeFunctionEvaluator {
 public:
  explicit ShapeFunctionEvaluator(const ShapeOptions& options);

  // One MLS solve at degree `degree` (−1: options.degree) for the stencil `nodes`
  // owned by x_owner, evaluated at x. node_moments (optional, §1.7): per node the
  // central moments ⟨(x − x_j)^β⟩_j, stride basis_size(dim, options.degree),
  // ordered like the basis; when given, p_j is the cell average of the basis.
  // Returns singular (coefficients unspecified) if no factorisation is accepted.
  SolveStatus compute(std::span<const Vec3> nodes, const Vec3& x_owner, const Vec3& x,
                      int degree = -1, std::span<const Real> node_moments = {});

  // compute() with the in-place part of the fallback chain (mls_stats.hpp): lower the
  // degree down to 0, then nearest node. Never leaves NaN. Counts into stats.
  void compute_robust(std::span<const Vec3> nodes, const Vec3& x_owner, const Vec3& x,
                      MlsStats& stats, std::span<const Real> node_moments = {});

  // Nearest-node fallback: coefficient 1 for the closest node's value, 0 elsewhere.
  void set_nearest(std::span<const Vec3> nodes, const Vec3& x);

  const ShapeOptions& options() const { return options_; }
  int n_nodes() const { return n_; }
  int n_components() const { return n_comp_; }
  int degree_used() const { return degree_used_; }
  SolveStatus status() const { return status_; }
  Real rcond() const { return rcond_; }  // accepted reciprocal condition estimate
  Real coefficient(int component, int node) const { return out_[component * n_ + node]; }
  std::span<const Real> component(int c) const {
    return {out_.data() + static_cast<std::size_t>(c) * n_, static_cast<std::size_t>(n_)};
  }

 private:
  using MatMax =
      Eigen::Matrix<Real, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxBasisSize, kMaxBasisSize>;

  template <class Kernel>
  void fill_weights(const Kernel& kernel, bool need_derivatives);
  void fill_weights_tensor(const TensorProductKernel& kernel, bool need_derivatives);
  bool factorise(int m);
  void solve_in_place(MatMax& b) const;
  void reserve(int n);

  ShapeOptions options_;
  int n_comp_ = 0;
  int n_ = 0;
  int degree_used_ = 0;
  SolveStatus status_ = SolveStatus::singular;
  Real rcond_ = 0.0;

  // Per-node work arrays, component-major ([c * n + j]); grown, never shrunk.
  std::vector<Vec3> xi_;
  std::vector<Real> basis_;   // p_j: [j * m + i]
  std::vector<Real> w_;       // W_j
  std::vector<Real> dw_;      // ∂W_j/∂ξ_k: [k * n + j]
  std::vector<Real> d2w_;     // ∂²W_j/∂ξ_k∂ξ_l, packed Hessian: [h * n + j]
  std::vector<Real> proj_;    // p_j^T γ,α: [c * n + j]
  std::vector<Real> out_;     // coefficients: [c * n + j]
  std::vector<Real> pd_;      // D^α p(ξ): [c * m + i]
  std::vector<Real> scaled_;  // W_j^(1/2) p_j: [j * m + i]
  std::vector<Real> corr_;    // right-hand-side corrections of one batch: [i * n + j]

  MatMax moment_;
  Eigen::LLT<MatMax> llt_;
  bool use_qr_ = false;
  Eigen::MatrixXd design_;  // fallback only
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr_;
  MatMax qr_r_;
  std::vector<int> qr_perm_;
};

}  // namespace frazil::mls
