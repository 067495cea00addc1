#include "mls/shape_functions.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.hpp"
#include "mls/kernel_cubic_spline.hpp"
#include "mls/kernel_exponential.hpp"
#include "mls/kernel_tensor_product.hpp"

namespace frazil::mls {
namespace {

template <class V>
void grow(V& v, std::size_t n) {
  if (v.size() < n) v.resize(n);
}

// (k, l) of a second-order multi-index.
void second_pair(const std::array<int, 3>& e, int& k, int& l) {
  k = -1;
  l = -1;
  for (int a = 0; a < 3; ++a) {
    if (e[a] == 2) {
      k = l = a;
      return;
    }
    if (e[a] == 1) (k < 0 ? k : l) = a;
  }
}

}  // namespace

void validate(const ShapeOptions& o) {
  if (o.dim != 2 && o.dim != 3) {
    throw InputError("mls: dim must be 2 or 3, got " + std::to_string(o.dim));
  }
  if (o.degree < 0 || o.degree > kMaxDegree) {
    throw InputError("mls: degree must be in [0, 4], got " + std::to_string(o.degree));
  }
  if (o.max_derivative < 0 || o.max_derivative > 3) {
    throw InputError("mls: max_derivative must be in [0, 3], got " +
                     std::to_string(o.max_derivative));
  }
  if (!(o.rcond_min > 0.0 && o.rcond_min < 1.0)) {
    throw InputError("mls: rcond_min must be in (0, 1), got " + std::to_string(o.rcond_min));
  }
  if (!(o.pivot_rel_min >= 0.0 && o.pivot_rel_min < 1.0)) {
    throw InputError("mls: pivot_rel_min must be in [0, 1), got " +
                     std::to_string(o.pivot_rel_min));
  }
  validate(o.kernel);
}

ShapeFunctionEvaluator::ShapeFunctionEvaluator(const ShapeOptions& options) : options_(options) {
  validate(options_);
  n_comp_ = frazil::mls::n_components(options_.dim, options_.max_derivative);
  pd_.resize(static_cast<std::size_t>(n_comp_) * kMaxBasisSize);
  moment_.resize(kMaxBasisSize, kMaxBasisSize);
  reserve(64);
}

void ShapeFunctionEvaluator::reserve(int n) {
  const auto nn = static_cast<std::size_t>(n);
  grow(xi_, nn);
  grow(basis_, nn * kMaxBasisSize);
  grow(w_, nn);
  grow(dw_, nn * 3);
  grow(d2w_, nn * 6);
  grow(proj_, nn * static_cast<std::size_t>(n_comp_));
  grow(out_, nn * static_cast<std::size_t>(n_comp_));
  grow(scaled_, nn * kMaxBasisSize);
  grow(corr_, nn * kMaxBasisSize);
}

template <class Kernel>
void ShapeFunctionEvaluator::fill_weights(const Kernel& kernel, bool need_derivatives) {
  const int dim = options_.dim;
  const int n = n_;
  const bool second = need_derivatives && options_.max_derivative >= 2;
  const int first2 = first_component(dim, 2);
  const int n_hess = dim * (dim + 1) / 2;
  const Vec3& xi = xi_[n];  // the evaluation point is stored after the nodes
  for (int j = 0; j < n; ++j) {
    const Vec3 r = xi_[j] - xi;
    const RadialWeight rw = kernel(r.norm());
    w_[j] = rw.w;
    if (!need_derivatives) continue;
    for (int k = 0; k < dim; ++k) dw_[k * n + j] = -rw.g1 * r[k];
    if (!second) continue;
    for (int h = 0; h < n_hess; ++h) {
      int k = 0;
      int l = 0;
      second_pair(multi_index(dim, first2 + h), k, l);
      d2w_[h * n + j] = rw.g2 * r[k] * r[l] + (k == l ? rw.g1 : 0.0);
    }
  }
}

void ShapeFunctionEvaluator::fill_weights_tensor(const TensorProductKernel& kernel,
                                                 bool need_derivatives) {
  const int dim = options_.dim;
  const int n = n_;
  const bool second = need_derivatives && options_.max_derivative >= 2;
  const int first2 = first_component(dim, 2);
  const int n_hess = dim * (dim + 1) / 2;
  const Vec3& xi = xi_[n];
  Vec3 grad;
  Mat3 hess;
  for (int j = 0; j < n; ++j) {
    kernel(xi_[j] - xi, w_[j], grad, hess);
    if (!need_derivatives) continue;
    for (int k = 0; k < dim; ++k) dw_[k * n + j] = grad[k];
    if (!second) continue;
    for (int h = 0; h < n_hess; ++h) {
      int k = 0;
      int l = 0;
      second_pair(multi_index(dim, first2 + h), k, l);
      d2w_[h * n + j] = hess(k, l);
    }
  }
}

bool ShapeFunctionEvaluator::factorise(int m) {
  const int n = n_;
  // Moment matrix M = Σ_j W_j p_j p_j^T = A^T A with A = W^(1/2) P^T (lower triangle).
  const Eigen::Map<const Eigen::MatrixXd> basis(basis_.data(), m, n);
  Eigen::Map<Eigen::MatrixXd> scaled(scaled_.data(), m, n);  // A^T
  for (int j = 0; j < n; ++j) scaled.col(j) = std::sqrt(w_[j]) * basis.col(j);
  moment_.setZero(m, m);
  moment_.selfadjointView<Eigen::Lower>().rankUpdate(scaled);
  const Real trace = moment_.diagonal().sum();
  if (!(trace > 0.0) || !std::isfinite(trace)) return false;

  use_qr_ = false;
  llt_.compute(moment_);
  if (llt_.info() == Eigen::Success) {
    Real min_pivot = std::numeric_limits<Real>::infinity();
    for (int a = 0; a < m; ++a) {
      const Real d = llt_.matrixLLT()(a, a);
      min_pivot = std::min(min_pivot, d * d);
    }
    const Real rc = llt_.rcond();
    if (min_pivot > options_.pivot_rel_min * trace && rc >= options_.rcond_min &&
        std::isfinite(rc)) {
      rcond_ = rc;
      return true;
    }
  }

  // Fallback: column-pivoted QR of the weighted design matrix A = W^(1/2) P^T (n × m).
  if (n < m) return false;
  design_ = scaled.transpose();
  qr_.compute(design_);
  qr_r_ = qr_.matrixQR().topLeftCorner(m, m).triangularView<Eigen::Upper>();
  const Real r_max = std::abs(qr_r_(0, 0));
  const Real r_min = std::abs(qr_r_(m - 1, m - 1));
  if (!(r_max > 0.0)) return false;
  const Real rc = (r_min / r_max) * (r_min / r_max);
  if (!(rc >= options_.rcond_min) || !std::isfinite(rc)) return false;
  qr_perm_.resize(m);
  for (int a = 0; a < m; ++a) qr_perm_[a] = qr_.colsPermutation().indices()(a);
  use_qr_ = true;
  rcond_ = rc;
  return true;
}

void ShapeFunctionEvaluator::solve_in_place(MatMax& b) const {
  if (!use_qr_) {
    llt_.solveInPlace(b);
    return;
  }
  // A Π = Q R  ⇒  M = A^T A = Π R^T R Π^T  ⇒  Y = Π R^-1 R^-T Π^T B.
  const auto m = b.rows();
  MatMax t(m, b.cols());
  for (Eigen::Index a = 0; a < m; ++a) t.row(a) = b.row(qr_perm_[a]);
  qr_r_.triangularView<Eigen::Upper>().transpose().solveInPlace(t);
  qr_r_.triangularView<Eigen::Upper>().solveInPlace(t);
  for (Eigen::Index a = 0; a < m; ++a) b.row(qr_perm_[a]) = t.row(a);
}

SolveStatus ShapeFunctionEvaluator::compute(std::span<const Vec3> nodes, const Vec3& x_owner,
                                            const Vec3& x, int degree,
                                            std::span<const Real> node_moments) {
  if (degree < 0) degree = options_.degree;
  if (degree > options_.degree) {
    throw InputError("mls: compute() degree " + std::to_string(degree) +
                     " exceeds the evaluator's degree " + std::to_string(options_.degree));
  }
  const int dim = options_.dim;
  const int m = basis_size(dim, degree);
  const int moment_stride = basis_size(dim, options_.degree);
  if (!node_moments.empty() && node_moments.size() < nodes.size() * moment_stride) {
    throw InputError("mls: node_moments holds " + std::to_string(node_moments.size()) +
                     " values, need " + std::to_string(nodes.size() * moment_stride));
  }
  n_ = static_cast<int>(nodes.size());
  degree_used_ = degree;
  status_ = SolveStatus::singular;
  reserve(n_ + 1);
  const int n = n_;
  if (n == 0) return status_;

  // Scaled coordinates (§1.2).
  Real h = 0.0;
  for (int j = 0; j < n; ++j) h = std::max(h, (nodes[j] - x_owner).norm());
  if (!(h > 0.0) || !std::isfinite(h)) h = 1.0;  // all nodes on the owner point: M is singular
  const Real inv_h = 1.0 / h;
  for (int j = 0; j < n; ++j) xi_[j] = (nodes[j] - x_owner) * inv_h;
  xi_[n] = (x - x_owner) * inv_h;
  if (dim == 2) {
    for (int j = 0; j <= n; ++j) xi_[j].z() = 0.0;
  }

  const int max_d = options_.max_derivative;
  const bool full = options_.mode == DerivativeMode::full && max_d >= 1;
  const Real support = options_.kernel.dilation;  // d_m in ξ units (max_j |ξ_j| = 1)
  switch (options_.kernel.kind) {
    case KernelKind::exponential:
      fill_weights(ExponentialKernel(support, options_.kernel.kappa), full);
      break;
    case KernelKind::cubic_spline:
      fill_weights(CubicSplineKernel(support), full);
      break;
    case KernelKind::exponential_tensor: {
      Vec3 extent = Vec3::Zero();
      for (int j = 0; j < n; ++j) extent = extent.cwiseMax(xi_[j].cwiseAbs());
      extent = extent.cwiseMax(Vec3::Constant(1e-6));
      fill_weights_tensor(TensorProductKernel(dim, support * extent, options_.kernel.kappa), full);
      break;
    }
  }

  for (int j = 0; j < n; ++j) {
    Real* pj = basis_.data() + static_cast<std::size_t>(j) * m;
    if (node_moments.empty()) {
      eval_basis(dim, degree, xi_[j], pj);
    } else {
      eval_averaged_basis(dim, degree, xi_[j], h,
                          node_moments.data() + static_cast<std::size_t>(j) * moment_stride, pj);
    }
  }
  if (!factorise(m)) return status_;

  eval_basis_derivatives(dim, degree, xi_[n], max_d, pd_.data());

  // γ,α = M⁻¹ (D^α p − M,α-terms) for all components, in batches of one derivative order
  // (the full-derivative right-hand sides of order k need the projections of order < k),
  // then the projections p_j^T γ,α. Small dense products through Eigen (no heap).
  const int n_comp = n_comp_;
  const int first2 = first_component(dim, 2);
  const int first3 = first_component(dim, 3);
  const Eigen::Map<const Eigen::MatrixXd> basis(basis_.data(), m, n);
  const Eigen::Map<const Eigen::MatrixXd> pd(pd_.data(), m, n_comp);
  Eigen::Map<Eigen::MatrixXd> proj(proj_.data(), n, n_comp);
  Eigen::Map<Eigen::MatrixXd> corr(corr_.data(), n, kMaxBasisSize);
  MatMax gamma;
  auto run_batch = [&](int c0, int c1, bool correct) {
    if (c1 <= c0) return;
    const int cnt = c1 - c0;
    gamma = pd.middleCols(c0, cnt);
    if (correct) {
      // Σ_j s_j p_j with s_j the weight-derivative combination of the component.
      for (int i = 0; i < cnt; ++i) {
        const int c = c0 + i;
        if (c < first2) {
          const int k = c - 1;
          for (int j = 0; j < n; ++j) corr(j, i) = dw_[k * n + j] * proj_[j];
        } else {
          int k = 0;
          int l = 0;
          second_pair(multi_index(dim, c), k, l);
          for (int j = 0; j < n; ++j) {
            corr(j, i) = dw_[k * n + j] * proj_[(l + 1) * n + j] +
                         dw_[l * n + j] * proj_[(k + 1) * n + j] +
                         d2w_[(c - first2) * n + j] * proj_[j];
          }
        }
      }
      gamma.noalias() -= basis * corr.leftCols(cnt);
    }
    solve_in_place(gamma);
    proj.middleCols(c0, cnt).noalias() = basis.transpose() * gamma;
  };
  if (full) {
    run_batch(0, 1, false);
    run_batch(1, std::min(first2, n_comp), true);
    run_batch(first2, std::min(first3, n_comp), true);
    run_batch(first3, n_comp, false);
  } else {
    run_batch(0, n_comp, false);
  }

  // Coefficients in physical units.
  Real scale[4] = {1.0, inv_h, inv_h * inv_h, inv_h * inv_h * inv_h};
  for (int c = 0; c < n_comp; ++c) {
    const int order = component_order(dim, c);
    const Real f = scale[order];
    Real* out = out_.data() + static_cast<std::size_t>(c) * n;
    const Real* pc = proj_.data() + static_cast<std::size_t>(c) * n;
    if (!full || c == 0 || c >= first3) {
      for (int j = 0; j < n; ++j) out[j] = f * w_[j] * pc[j];
    } else if (c < first2) {
      const int k = c - 1;
      for (int j = 0; j < n; ++j) out[j] = f * (w_[j] * pc[j] + dw_[k * n + j] * proj_[j]);
    } else {
      int k = 0;
      int l = 0;
      second_pair(multi_index(dim, c), k, l);
      for (int j = 0; j < n; ++j) {
        out[j] =
            f * (w_[j] * pc[j] + dw_[l * n + j] * proj_[(k + 1) * n + j] +
                 dw_[k * n + j] * proj_[(l + 1) * n + j] + d2w_[(c - first2) * n + j] * proj_[j]);
      }
    }
  }
  status_ = use_qr_ ? SolveStatus::qr : SolveStatus::cholesky;
  return status_;
}

void ShapeFunctionEvaluator::set_nearest(std::span<const Vec3> nodes, const Vec3& x) {
  n_ = static_cast<int>(nodes.size());
  reserve(n_ + 1);
  std::fill(out_.begin(), out_.begin() + static_cast<std::ptrdiff_t>(n_) * n_comp_, 0.0);
  int best = -1;
  Real best_d = std::numeric_limits<Real>::infinity();
  for (int j = 0; j < n_; ++j) {
    const Real d = (nodes[j] - x).squaredNorm();
    if (d < best_d) {
      best_d = d;
      best = j;
    }
  }
  if (best >= 0) out_[best] = 1.0;
  degree_used_ = -1;
  status_ = SolveStatus::singular;
  rcond_ = 0.0;
}

void ShapeFunctionEvaluator::compute_robust(std::span<const Vec3> nodes, const Vec3& x_owner,
                                            const Vec3& x, MlsStats& stats,
                                            std::span<const Real> node_moments) {
  ++stats.n_points;
  for (int p = options_.degree; p >= 0; --p) {
    const SolveStatus s = compute(nodes, x_owner, x, p, node_moments);
    if (s != SolveStatus::singular) {
      if (s == SolveStatus::qr) ++stats.n_qr;
      if (p < options_.degree) ++stats.n_degree_lowered;
      stats.min_rcond = std::min(stats.min_rcond, rcond_);
      return;
    }
  }
  set_nearest(nodes, x);
  ++stats.n_nearest;
}

}  // namespace frazil::mls
