#include "mls/stencil.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include <omp.h>

#include "core/error.hpp"
#include "mls/polynomial_basis.hpp"

namespace frazil::mls {

int default_stencil_size(int dim, int degree) {
  static constexpr int kSize[2][4] = {{9, 16, 25, 36}, {15, 30, 56, 88}};
  basis_size(dim, degree);  // validates dim and degree
  return kSize[dim - 2][std::max(degree, 1) - 1];
}

void validate(const StencilOptions& o) {
  default_stencil_size(o.dim, o.degree);
  if (o.k < 0) throw InputError("mls: stencil size k must be ≥ 0, got " + std::to_string(o.k));
  if (!(o.boundary_factor >= 1.0) || !std::isfinite(o.boundary_factor)) {
    throw InputError("mls: stencil boundary_factor must be ≥ 1, got " +
                     std::to_string(o.boundary_factor));
  }
  if (!(o.extra_radius_factor >= 0.0) || !std::isfinite(o.extra_radius_factor)) {
    throw InputError("mls: stencil extra_radius_factor must be ≥ 0, got " +
                     std::to_string(o.extra_radius_factor));
  }
}

Index Stencils::max_size() const {
  Index best = 0;
  for (Index i = 0; i < size(); ++i) best = std::max(best, offsets[i + 1] - offsets[i]);
  return best;
}

StencilBuilder::StencilBuilder(int dim, std::span<const Vec3> nodes,
                               std::span<const Vec3> extra_points)
    : dim_(dim),
      nodes_(nodes),
      extra_(extra_points),
      node_index_(dim, nodes),
      extra_index_(dim, extra_points) {}

void StencilBuilder::query(const Vec3& q, Index k, Real extra_radius_factor,
                           std::vector<Index>& out, bool complete_ties) const {
  k = std::min(k, n_nodes());
  out.resize(static_cast<std::size_t>(k));
  thread_local std::vector<Real> dist2;
  if (dist2.size() < out.size()) dist2.resize(out.size());
  const Index found = node_index_.knn(q, k, out.data(), dist2.data());
  out.resize(static_cast<std::size_t>(found));
  Real r2 = found > 0 ? dist2[found - 1] : 0.0;
  if (complete_ties && found > 0 && found < n_nodes()) {
    // The whole shell of nodes tied with the k-th: a radius search, closest first.
    const Real r = std::sqrt(r2) * (1.0 + kTieTolerance);
    thread_local std::vector<Index> shell;
    node_index_.within(q, r, shell);
    if (shell.size() > out.size()) out.assign(shell.begin(), shell.end());
    const Vec3 d = nodes_[out.back()] - q;
    r2 = dim_ == 2 ? d.head<2>().squaredNorm() : d.squaredNorm();
  }
  if (n_extra() == 0 || found == 0 || extra_radius_factor <= 0.0) return;
  thread_local std::vector<Index> extra;
  const Real radius = extra_radius_factor * std::sqrt(r2);
  extra_index_.within(q, radius, extra);
  for (Index e : extra) out.push_back(n_nodes() + e);
}

Stencils StencilBuilder::build(std::span<const Vec3> owners, const StencilOptions& options,
                               std::span<const std::uint8_t> near_boundary) const {
  validate(options);
  if (options.dim != dim_) {
    throw InputError("mls: stencil options dim " + std::to_string(options.dim) +
                     " differs from the builder's " + std::to_string(dim_));
  }
  if (!near_boundary.empty() && near_boundary.size() != owners.size()) {
    throw InputError("mls: near_boundary has " + std::to_string(near_boundary.size()) +
                     " flags for " + std::to_string(owners.size()) + " owners");
  }
  const Index k = options.k > 0 ? options.k : default_stencil_size(options.dim, options.degree);
  const auto k_boundary = static_cast<Index>(std::ceil(k * options.boundary_factor));
  const auto n = static_cast<Index>(owners.size());

  Stencils st;
  st.offsets.assign(static_cast<std::size_t>(n) + 1, 0);
  std::vector<std::vector<Index>> per_thread(static_cast<std::size_t>(omp_get_max_threads()));
#pragma omp parallel if (n >= 1024)  // fork/join costs more for small sets
  {
    const int t = omp_get_thread_num();
    const int nt = omp_get_num_threads();
    // Contiguous block of owners per thread so the rows can be concatenated in order.
    const Index lo = static_cast<Index>(static_cast<std::int64_t>(n) * t / nt);
    const Index hi = static_cast<Index>(static_cast<std::int64_t>(n) * (t + 1) / nt);
    std::vector<Index>& local = per_thread[t];
    std::vector<Index> row;
    for (Index i = lo; i < hi; ++i) {
      const bool boundary = !near_boundary.empty() && near_boundary[i] != 0;
      query(owners[i], boundary ? k_boundary : k, options.extra_radius_factor, row,
            options.complete_ties);
      st.offsets[i + 1] = static_cast<Index>(row.size());
      local.insert(local.end(), row.begin(), row.end());
    }
#pragma omp barrier
#pragma omp single
    {
      for (Index i = 0; i < n; ++i) st.offsets[i + 1] += st.offsets[i];
      st.nodes.resize(static_cast<std::size_t>(st.offsets[n]));
    }
    std::copy(local.begin(), local.end(), st.nodes.begin() + st.offsets[lo]);
  }
  return st;
}

}  // namespace frazil::mls
