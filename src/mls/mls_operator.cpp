#include "mls/mls_operator.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include <omp.h>

#include "core/error.hpp"
#include "mls/polynomial_basis.hpp"

namespace frazil::mls {
namespace {

// Below these row counts the OpenMP fork/join costs more than it saves.
constexpr Index kMinRowsApply = 4096;
constexpr Index kMinRowsBuild = 256;

void check_sizes(const MlsOperator& op, std::span<const Real> field, std::span<Real> out,
                 std::size_t per_row, const char* what) {
  if (field.size() != static_cast<std::size_t>(op.n_columns())) {
    throw InputError(std::string("mls: ") + what + ": field has " + std::to_string(field.size()) +
                     " values, operator has " + std::to_string(op.n_columns()) + " columns");
  }
  if (out.size() != static_cast<std::size_t>(op.n_rows()) * per_row) {
    throw InputError(std::string("mls: ") + what + ": output has " + std::to_string(out.size()) +
                     " values, need " +
                     std::to_string(static_cast<std::size_t>(op.n_rows()) * per_row));
  }
}

// Per-thread scratch of the builder: stencil positions and moments, gathered per row.
struct RowScratch {
  std::vector<Vec3> pos;
  std::vector<Real> moments;
  std::vector<Index> ids;

  void gather(const StencilBuilder& b, std::span<const Index> nodes,
              std::span<const Real> node_moments, int stride) {
    pos.resize(nodes.size());
    for (std::size_t j = 0; j < nodes.size(); ++j) pos[j] = b.position(nodes[j]);
    if (node_moments.empty()) return;
    moments.resize(nodes.size() * stride);
    for (std::size_t j = 0; j < nodes.size(); ++j) {
      std::copy_n(node_moments.data() + static_cast<std::size_t>(nodes[j]) * stride, stride,
                  moments.data() + j * stride);
    }
  }
  std::span<const Real> moment_span(std::span<const Real> node_moments) const {
    return node_moments.empty() ? std::span<const Real>{} : std::span<const Real>(moments);
  }
};

}  // namespace

void MlsOperator::apply(int component, std::span<const Real> field, std::span<Real> out) const {
  if (component < 0 || component >= n_comp_) {
    throw InputError("mls: apply: component " + std::to_string(component) + " not in [0, " +
                     std::to_string(n_comp_) + ")");
  }
  apply_block(component, 1, field, out);
}

void MlsOperator::apply_gradient(std::span<const Real> field, std::span<Real> out) const {
  if (max_derivative_ < 1) throw InputError("mls: apply_gradient needs max_derivative ≥ 1");
  apply_block(1, dim_, field, out);
}

void MlsOperator::apply_hessian(std::span<const Real> field, std::span<Real> out) const {
  if (max_derivative_ < 2) throw InputError("mls: apply_hessian needs max_derivative ≥ 2");
  apply_block(first_component(dim_, 2), dim_ * (dim_ + 1) / 2, field, out);
}

void MlsOperator::apply_block(int first, int count, std::span<const Real> field,
                              std::span<Real> out) const {
  if (first < 0 || count < 1 || first + count > n_comp_) {
    throw InputError("mls: apply_block: components [" + std::to_string(first) + ", " +
                     std::to_string(first + count) + ") not in [0, " + std::to_string(n_comp_) +
                     ")");
  }
  check_sizes(*this, field, out, static_cast<std::size_t>(count), "apply");
  const Index n_rows = this->n_rows();
  const int nc = n_comp_;
  const Real* f = field.data();
  const Real* cf = coeffs_.data();
  const Index* cols = columns_.data();
  const Index* off = offsets_.data();
#pragma omp parallel for schedule(static) if (n_rows >= kMinRowsApply)
  for (Index r = 0; r < n_rows; ++r) {
    Real acc[kMaxBasisSize] = {};
    for (Index nz = off[r]; nz < off[r + 1]; ++nz) {
      const Real v = f[cols[nz]];
      const Real* c = cf + static_cast<std::size_t>(nz) * nc + first;
      for (int i = 0; i < count; ++i) acc[i] += c[i] * v;
    }
    Real* o = out.data() + static_cast<std::size_t>(r) * count;
    for (int i = 0; i < count; ++i) o[i] = acc[i];
  }
}

MlsOperator build_operator(const StencilBuilder& builder, const Stencils& stencils,
                           std::span<const Vec3> owner_points, std::span<const Vec3> eval_points,
                           std::span<const Index> eval_owner, const OperatorOptions& options,
                           std::span<const Real> node_moments) {
  const ShapeOptions& so = options.shape;
  validate(so);
  if (so.dim != builder.dim()) {
    throw InputError("mls: operator dim " + std::to_string(so.dim) + " differs from the stencil " +
                     "builder's " + std::to_string(builder.dim()));
  }
  if (so.degree < 1) throw InputError("mls: operator degree must be 1..4");
  if (owner_points.size() != static_cast<std::size_t>(stencils.size())) {
    throw InputError("mls: " + std::to_string(owner_points.size()) + " owner points for " +
                     std::to_string(stencils.size()) + " stencils");
  }
  if (eval_owner.size() != eval_points.size()) {
    throw InputError("mls: " + std::to_string(eval_points.size()) + " evaluation points but " +
                     std::to_string(eval_owner.size()) + " owners");
  }
  if (!(options.enlarge_factor > 1.0)) {
    throw InputError("mls: enlarge_factor must be > 1, got " +
                     std::to_string(options.enlarge_factor));
  }
  const int stride = basis_size(so.dim, so.degree);
  if (!node_moments.empty() &&
      node_moments.size() != static_cast<std::size_t>(builder.n_total()) * stride) {
    throw InputError("mls: node_moments holds " + std::to_string(node_moments.size()) +
                     " values, need " + std::to_string(builder.n_total()) + " × " +
                     std::to_string(stride));
  }
  for (Index nd : stencils.nodes) {
    if (nd < 0 || nd >= builder.n_total()) {
      throw InputError("mls: stencil node id " + std::to_string(nd) + " outside [0, " +
                       std::to_string(builder.n_total()) + ")");
    }
  }

  MlsOperator op;
  op.dim_ = so.dim;
  op.max_derivative_ = so.max_derivative;
  op.n_comp_ = n_components(so.dim, so.max_derivative);
  op.n_columns_ = builder.n_total();
  const auto n_rows = static_cast<Index>(eval_points.size());
  const int nc = op.n_comp_;

  // Rows sized by their owner's stencil; failed rows are redone after the parallel pass.
  op.offsets_.assign(static_cast<std::size_t>(n_rows) + 1, 0);
  for (Index r = 0; r < n_rows; ++r) {
    const Index o = eval_owner[r];
    if (o < 0 || o >= stencils.size()) {
      throw InputError("mls: evaluation point " + std::to_string(r) + " has owner " +
                       std::to_string(o) + " outside [0, " + std::to_string(stencils.size()) + ")");
    }
    op.offsets_[r + 1] = op.offsets_[r] + (stencils.offsets[o + 1] - stencils.offsets[o]);
  }
  op.columns_.resize(static_cast<std::size_t>(op.offsets_[n_rows]));
  op.coeffs_.assign(op.columns_.size() * nc, 0.0);
  op.row_degree_.assign(static_cast<std::size_t>(n_rows), so.degree);
  std::vector<std::uint8_t> failed(static_cast<std::size_t>(n_rows), 0);

  MlsStats stats;
#pragma omp parallel if (n_rows >= kMinRowsBuild)
  {
    ShapeFunctionEvaluator ev(so);
    RowScratch scratch;
    MlsStats local;
#pragma omp for schedule(dynamic, 256)
    for (Index r = 0; r < n_rows; ++r) {
      const Index o = eval_owner[r];
      const std::span<const Index> nodes = stencils[o];
      scratch.gather(builder, nodes, node_moments, stride);
      const SolveStatus s = ev.compute(scratch.pos, owner_points[o], eval_points[r], so.degree,
                                       scratch.moment_span(node_moments));
      if (s == SolveStatus::singular) {
        failed[r] = 1;
        continue;
      }
      ++local.n_points;
      if (s == SolveStatus::qr) ++local.n_qr;
      local.min_rcond = std::min(local.min_rcond, ev.rcond());
      const Index base = op.offsets_[r];
      for (std::size_t j = 0; j < nodes.size(); ++j) {
        op.columns_[base + j] = nodes[j];
        for (int c = 0; c < nc; ++c) {
          op.coeffs_[(base + j) * nc + c] = ev.coefficient(c, static_cast<int>(j));
        }
      }
    }
#pragma omp critical(mls_operator_stats)
    stats.merge(local);
  }

  // Fallback rows, serially (rare): enlarge the stencil, then lower the degree, then nearest.
  struct Redone {
    Index row;
    std::vector<Index> cols;
    std::vector<Real> coeffs;
  };
  std::vector<Redone> redone;
  ShapeFunctionEvaluator ev(so);
  RowScratch scratch;
  for (Index r = 0; r < n_rows; ++r) {
    if (!failed[r]) continue;
    const Index o = eval_owner[r];
    const std::span<const Index> nodes = stencils[o];
    scratch.ids.assign(nodes.begin(), nodes.end());
    if (options.enlarge_on_failure) {
      const auto k =
          static_cast<Index>(std::ceil(options.enlarge_factor * static_cast<Real>(nodes.size())));
      std::vector<Index> bigger;
      builder.query(owner_points[o], k, options.extra_radius_factor, bigger);
      // Keep any extra ids of the original stencil the query may not return.
      for (Index id : nodes) {
        if (std::find(bigger.begin(), bigger.end(), id) == bigger.end()) bigger.push_back(id);
      }
      if (bigger.size() > nodes.size()) {
        scratch.ids = std::move(bigger);
        ++stats.n_enlarged;
      }
    }
    scratch.gather(builder, scratch.ids, node_moments, stride);
    MlsStats local;
    ev.compute_robust(scratch.pos, owner_points[o], eval_points[r], local,
                      scratch.moment_span(node_moments));
    stats.merge(local);
    op.row_degree_[r] = ev.degree_used();
    Redone row{r, scratch.ids, std::vector<Real>(scratch.ids.size() * nc)};
    for (std::size_t j = 0; j < scratch.ids.size(); ++j) {
      for (int c = 0; c < nc; ++c) row.coeffs[j * nc + c] = ev.coefficient(c, static_cast<int>(j));
    }
    redone.push_back(std::move(row));
  }

  if (!redone.empty()) {
    // Re-pack the CSR arrays with the new row sizes.
    std::vector<Index> offsets(static_cast<std::size_t>(n_rows) + 1, 0);
    std::size_t next = 0;
    for (Index r = 0; r < n_rows; ++r) {
      Index len = op.offsets_[r + 1] - op.offsets_[r];
      if (next < redone.size() && redone[next].row == r) {
        len = static_cast<Index>(redone[next].cols.size());
        ++next;
      }
      offsets[r + 1] = offsets[r] + len;
    }
    std::vector<Index> columns(static_cast<std::size_t>(offsets[n_rows]));
    std::vector<Real> coeffs(columns.size() * nc);
    next = 0;
    for (Index r = 0; r < n_rows; ++r) {
      if (next < redone.size() && redone[next].row == r) {
        std::copy(redone[next].cols.begin(), redone[next].cols.end(), columns.begin() + offsets[r]);
        std::copy(redone[next].coeffs.begin(), redone[next].coeffs.end(),
                  coeffs.begin() + static_cast<std::ptrdiff_t>(offsets[r]) * nc);
        ++next;
      } else {
        std::copy(op.columns_.begin() + op.offsets_[r], op.columns_.begin() + op.offsets_[r + 1],
                  columns.begin() + offsets[r]);
        std::copy(op.coeffs_.begin() + static_cast<std::ptrdiff_t>(op.offsets_[r]) * nc,
                  op.coeffs_.begin() + static_cast<std::ptrdiff_t>(op.offsets_[r + 1]) * nc,
                  coeffs.begin() + static_cast<std::ptrdiff_t>(offsets[r]) * nc);
      }
    }
    op.offsets_ = std::move(offsets);
    op.columns_ = std::move(columns);
    op.coeffs_ = std::move(coeffs);
  }
  op.stats_ = stats;
  return op;
}

}  // namespace frazil::mls
