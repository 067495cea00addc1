#include "coupling/mls_interpolation.hpp"

#include <memory>
#include <string>

#include "core/error.hpp"
#include "fluid/mls_face_reconstruction.hpp"
#include "mls/polynomial_basis.hpp"
#include "mls/shape_functions.hpp"

namespace frazil::coupling {
namespace {

mls::ShapeOptions shape_options(int dim, const MlsInterpolationOptions& o) {
  mls::ShapeOptions s;
  s.dim = dim;
  s.degree = o.degree;
  s.max_derivative = 0;  // values only
  s.kernel = o.kernel;
  return s;
}

// One evaluator per thread, rebuilt when another interpolator with other options uses it.
mls::ShapeFunctionEvaluator& thread_evaluator(const mls::ShapeOptions& o) {
  thread_local std::unique_ptr<mls::ShapeFunctionEvaluator> ev;
  if (!ev || ev->options().dim != o.dim || ev->options().degree != o.degree ||
      ev->options().max_derivative != o.max_derivative ||
      ev->options().kernel.kind != o.kernel.kind ||
      ev->options().kernel.dilation != o.kernel.dilation ||
      ev->options().kernel.kappa != o.kernel.kappa)
    ev = std::make_unique<mls::ShapeFunctionEvaluator>(o);
  return *ev;
}

}  // namespace

void MlsInterpolationOptions::validate() const {
  auto fail = [](const std::string& m) { throw InputError("coupling: MLS interpolation: " + m); };
  if (degree < 1 || degree > 3) fail("degree must be in 1..3, got " + std::to_string(degree));
  if (stencil_size < 0) fail("stencil_size must be >= 0 (0 = default)");
  if (!(boundary_factor >= 1)) fail("boundary_factor must be >= 1");
  mls::validate(kernel);
}

MlsPointInterpolator::MlsPointInterpolator(const mesh::Mesh& mesh,
                                           const MlsInterpolationOptions& options)
    : mesh_(&mesh), options_(options) {
  options_.validate();
  const int dim = mesh.dim();
  const Index n = mesh.n_cells();
  std::vector<Vec3> centroids(static_cast<std::size_t>(n));
  for (Index c = 0; c < n; ++c) centroids[c] = mesh.cell_centroid(c);

  // Cells within two face layers of the boundary get the enlarged (one-sided) stencil, as in
  // the fluid's reconstruction (fluid/mls_face_reconstruction.cpp).
  std::vector<std::uint8_t> near(static_cast<std::size_t>(n), 0);
  for (Index f = mesh.n_internal_faces(); f < mesh.n_faces(); ++f) near[mesh.owner(f)] = 1;
  std::vector<std::uint8_t> next = near;
  for (Index c = 0; c < n; ++c)
    if (near[c])
      for (const Index nb : mesh.cell_cells(c)) next[nb] = 1;
  near.swap(next);

  const mls::StencilBuilder builder(dim, centroids);
  mls::StencilOptions so;
  so.dim = dim;
  so.degree = options_.degree;
  so.k = options_.stencil_size;
  so.boundary_factor = options_.boundary_factor;
  stencils_ = builder.build(centroids, so, near);

  pos_.resize(stencils_.nodes.size());
  for (std::size_t k = 0; k < pos_.size(); ++k) pos_[k] = centroids[stencils_.nodes[k]];
  if (options_.cell_averages) {
    moment_stride_ = mls::basis_size(dim, options_.degree);
    const std::vector<Real> cell = fluid::cell_central_moments(mesh, options_.degree);
    moments_.resize(stencils_.nodes.size() * static_cast<std::size_t>(moment_stride_));
    for (std::size_t k = 0; k < stencils_.nodes.size(); ++k)
      std::copy_n(cell.data() + static_cast<std::size_t>(stencils_.nodes[k]) * moment_stride_,
                  moment_stride_, moments_.data() + k * moment_stride_);
  }
}

std::span<const Real> MlsPointInterpolator::moments(Index host) const {
  if (moments_.empty()) return {};
  const auto s = static_cast<std::size_t>(moment_stride_);
  return {moments_.data() + static_cast<std::size_t>(stencils_.offsets[host]) * s,
          static_cast<std::size_t>(stencils_.offsets[host + 1] - stencils_.offsets[host]) * s};
}

const Real* MlsPointInterpolator::evaluate(const Vec3& x, Index host) const {
  mls::ShapeFunctionEvaluator& ev = thread_evaluator(shape_options(mesh_->dim(), options_));
  const std::span<const Vec3> nodes = positions(host);
  const std::span<const Real> mom = moments(host);
  if (ev.compute(nodes, mesh_->cell_centroid(host), x, -1, mom) == mls::SolveStatus::singular) {
    mls::MlsStats stats;  // lower degree, then nearest node
    ev.compute_robust(nodes, mesh_->cell_centroid(host), x, stats, mom);
    fallbacks_.fetch_add(1, std::memory_order_relaxed);
  }
  return ev.component(0).data();
}

Vec3 MlsPointInterpolator::at(const Vec3& x, Index host, std::span<const Vec3> u) const {
  const Real* phi = evaluate(x, host);
  const std::span<const Index> st = stencils_[host];
  Vec3 v = Vec3::Zero();
  for (std::size_t j = 0; j < st.size(); ++j) v += phi[j] * u[static_cast<std::size_t>(st[j])];
  return v;
}

void MlsPointInterpolator::shape_functions(const Vec3& x, Index host,
                                           std::vector<Real>& phi) const {
  const Real* p = evaluate(x, host);
  phi.assign(p, p + stencils_[host].size());
}

}  // namespace frazil::coupling
