#include "coupling/solid_fraction.hpp"

#include <algorithm>
#include <sstream>
#include <string>

#include "core/error.hpp"
#include "coupling/particle_measure.hpp"
#include "coupling/smoothing.hpp"

namespace frazil::coupling {

DepositionMethod deposition_method_from_name(std::string_view name) {
  if (name == "divided_volume") return DepositionMethod::divided_volume;
  if (name == "centroid") return DepositionMethod::centroid;
  throw InputError("unknown deposition method '" + std::string(name) +
                   "'; valid: divided_volume, centroid");
}

SolidFraction::SolidFraction(const mesh::Mesh& mesh, const mesh::PointLocator& locator,
                             DepositionParams params)
    : mesh_(&mesh), locator_(&locator), params_(params) {
  const int dim = mesh.dim();
  cap_ = params.alpha_cap > 0 ? params.alpha_cap : (dim == 2 ? 0.90 : 0.70);
  if (!(cap_ < 1)) throw InputError("coupling: alpha_cap must be in (0, 1)");
  const int nq = params.method == DepositionMethod::centroid ? 1 : params.quadrature_points;
  unit_q_ = unit_particle_quadrature(dim, nq);
  if (params.smoothing_bandwidth > 0)
    smoother_ = std::make_unique<DiffusionSmoother>(mesh, params.smoothing_bandwidth);
  alpha_.assign(static_cast<std::size_t>(mesh.n_cells()), 0);
  alpha_raw_ = alpha_;
}

SolidFraction::~SolidFraction() = default;

DepositionReport SolidFraction::deposit(std::span<const Vec3> x, std::span<const Real> radius,
                                        std::span<Index> host) {
  DepositionReport rep;
  const int dim = mesh_->dim();
  const auto np = static_cast<Index>(x.size());
  const Index nq = static_cast<Index>(unit_q_.size());
  offset_.assign(1, 0);
  cell_.clear();
  weight_.clear();
  offset_.reserve(static_cast<std::size_t>(np) + 1);
  std::vector<Index> qcell(static_cast<std::size_t>(nq));
  std::fill(alpha_raw_.begin(), alpha_raw_.end(), 0.0);
  for (Index p = 0; p < np; ++p) {
    Index h = host[p];
    if (h == kInvalidIndex || !locator_->contains(h, x[p])) h = locator_->locate_from(x[p], h);
    if (h == kInvalidIndex) h = locator_->locate(x[p]);
    if (h == kInvalidIndex) {
      std::ostringstream m;
      m << "coupling: particle " << p << " at (" << x[p].transpose() << ") is outside the mesh";
      throw RunError(m.str());
    }
    host[p] = h;
    const Real measure = particle_measure(radius[p], dim);
    rep.particle_measure += measure;
    for (Index q = 0; q < nq; ++q) {
      const Vec3 xq = x[p] + radius[p] * unit_q_[q];
      Index c = locator_->contains(h, xq) ? h : locator_->locate_from(xq, h);
      if (c == kInvalidIndex) {
        c = h;
        ++rep.outside_points;
      }
      qcell[q] = c;
    }
    std::sort(qcell.begin(), qcell.end());
    const Real w = Real(1) / nq;
    for (Index q = 0; q < nq;) {
      Index e = q;
      while (e < nq && qcell[e] == qcell[q]) ++e;
      cell_.push_back(qcell[q]);
      weight_.push_back(w * (e - q));
      alpha_raw_[qcell[q]] += w * (e - q) * measure;
      q = e;
    }
    offset_.push_back(static_cast<Index>(cell_.size()));
  }
  for (Index c = 0; c < mesh_->n_cells(); ++c) alpha_raw_[c] /= mesh_->cell_volume(c);
  if (smoother_) smoother_->smooth(alpha_raw_);
  for (Index c = 0; c < mesh_->n_cells(); ++c) {
    const Real a = alpha_raw_[c];
    rep.deposited += a * mesh_->cell_volume(c);
    rep.max_alpha = std::max(rep.max_alpha, a);
    if (a > cap_) ++rep.capped_cells;
    alpha_[c] = std::min(a, cap_);
  }
  return rep;
}

void SolidFraction::distribute(std::span<const Real> q, std::vector<Real>& out) const {
  out.assign(static_cast<std::size_t>(mesh_->n_cells()), 0);
  for (Index p = 0; p < n_particles(); ++p)
    for (Index k = offset_[p]; k < offset_[p + 1]; ++k) out[cell_[k]] += weight_[k] * q[p];
  if (smoother_) {
    for (Index c = 0; c < mesh_->n_cells(); ++c) out[c] /= mesh_->cell_volume(c);
    smoother_->smooth(out);
    for (Index c = 0; c < mesh_->n_cells(); ++c) out[c] *= mesh_->cell_volume(c);
  }
}

void SolidFraction::distribute(std::span<const Vec3> q, std::vector<Vec3>& out) const {
  out.assign(static_cast<std::size_t>(mesh_->n_cells()), Vec3::Zero());
  for (Index p = 0; p < n_particles(); ++p)
    for (Index k = offset_[p]; k < offset_[p + 1]; ++k) out[cell_[k]] += weight_[k] * q[p];
  if (smoother_) {
    std::vector<Real> comp(out.size());
    for (int i = 0; i < 3; ++i) {
      for (std::size_t c = 0; c < out.size(); ++c)
        comp[c] = out[c][i] / mesh_->cell_volume(static_cast<Index>(c));
      smoother_->smooth(comp);
      for (std::size_t c = 0; c < out.size(); ++c)
        out[c][i] = comp[c] * mesh_->cell_volume(static_cast<Index>(c));
    }
  }
}

Real SolidFraction::average(Index p, std::span<const Real> f) const {
  Real s = 0;
  for (Index k = offset_[p]; k < offset_[p + 1]; ++k) s += weight_[k] * f[cell_[k]];
  return s;
}

}  // namespace frazil::coupling
