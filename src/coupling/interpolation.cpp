#include "coupling/interpolation.hpp"

#include <algorithm>
#include <string>

#include <Eigen/LU>

#include "core/error.hpp"

namespace frazil::coupling {

InterpolationKind interpolation_from_name(std::string_view name) {
  if (name == "taylor") return InterpolationKind::taylor;
  if (name == "mls") return InterpolationKind::mls;
  if (name == "host_cell") return InterpolationKind::host_cell;
  throw InputError("unknown interpolation '" + std::string(name) +
                   "'; valid: taylor, mls, host_cell");
}

std::string_view interpolation_name(InterpolationKind kind) {
  switch (kind) {
    case InterpolationKind::taylor:
      return "taylor";
    case InterpolationKind::mls:
      return "mls";
    case InterpolationKind::host_cell:
      return "host_cell";
  }
  return "taylor";
}

VelocityInterpolator::VelocityInterpolator(const mesh::Mesh& mesh, InterpolationKind kind,
                                           const MlsInterpolationOptions& mls)
    : mesh_(&mesh), kind_(kind) {
  const Index n = mesh.n_cells();
  if (kind == InterpolationKind::mls) {
    mls_ = std::make_unique<MlsPointInterpolator>(mesh, mls);
  }
  if (kind == InterpolationKind::mls && !mls.cell_averages) {
    // The shape functions at the centroids do not depend on u: computed once.
    centroid_phi_offset_.assign(1, 0);
    std::vector<Real> phi;
    for (Index c = 0; c < n; ++c) {
      mls_->shape_functions(mesh.cell_centroid(c), c, phi);
      centroid_phi_.insert(centroid_phi_.end(), phi.begin(), phi.end());
      centroid_phi_offset_.push_back(static_cast<Index>(centroid_phi_.size()));
    }
    anchor_.assign(static_cast<std::size_t>(n), Vec3::Zero());
  }
  inv_moment_.assign(static_cast<std::size_t>(n), Mat3::Zero());
  grad_.assign(static_cast<std::size_t>(n), Mat3::Zero());
  u_.assign(static_cast<std::size_t>(n), Vec3::Zero());
  stencil_offset_.assign(1, 0);
  std::vector<Index> st;
  for (Index c = 0; c < n; ++c) {
    // Face neighbours; if they do not span the space (a corner triangle has one), the
    // neighbours of the neighbours too.
    for (int ring = 1; ring <= 2; ++ring) {
      st.clear();
      for (Index nb : mesh.cell_cells(c)) st.push_back(nb);
      if (ring == 2) {
        const std::size_t first = st.size();
        for (std::size_t k = 0; k < first; ++k)
          for (Index nb2 : mesh.cell_cells(st[k]))
            if (nb2 != c && std::find(st.begin(), st.end(), nb2) == st.end()) st.push_back(nb2);
      }
      Mat3 m = Mat3::Zero();
      for (Index nb : st) {
        const Vec3 d = mesh.cell_centroid(nb) - mesh.cell_centroid(c);
        m += d * d.transpose() / d.squaredNorm();
      }
      if (mesh.dim() == 2) m(2, 2) = 1;  // z stays out of the fit
      const Eigen::FullPivLU<Mat3> lu(m);
      if (lu.isInvertible() || ring == 2) {
        inv_moment_[static_cast<std::size_t>(c)] =
            lu.isInvertible() ? Mat3(lu.inverse()) : Mat3::Zero();
        break;
      }
    }
    stencil_.insert(stencil_.end(), st.begin(), st.end());
    stencil_offset_.push_back(static_cast<Index>(stencil_.size()));
  }
}

void VelocityInterpolator::update(const fluid::VectorField& u) {
  const Index n = mesh_->n_cells();
  for (Index c = 0; c < n; ++c) u_[static_cast<std::size_t>(c)] = u.at(c);
  if (kind_ == InterpolationKind::host_cell) return;
  if (!anchor_.empty()) {
    for (Index c = 0; c < n; ++c) {  // anchor: u_c - u_MLS(x_c)
      const std::span<const Index> st = mls_->stencil(c);
      Vec3 at_centroid = Vec3::Zero();
      for (std::size_t j = 0; j < st.size(); ++j) {
        at_centroid += centroid_phi_[static_cast<std::size_t>(centroid_phi_offset_[c]) + j] *
                       u_[static_cast<std::size_t>(st[j])];
      }
      anchor_[static_cast<std::size_t>(c)] = u_[static_cast<std::size_t>(c)] - at_centroid;
    }
  }
  for (Index c = 0; c < n; ++c) {
    Mat3 rhs = Mat3::Zero();  // sum w d (u_n - u_c)^T
    const Vec3 uc = u_[static_cast<std::size_t>(c)];
    for (Index k = stencil_offset_[c]; k < stencil_offset_[c + 1]; ++k) {
      const Index nb = stencil_[static_cast<std::size_t>(k)];
      const Vec3 d = mesh_->cell_centroid(nb) - mesh_->cell_centroid(c);
      rhs += d * (u_[static_cast<std::size_t>(nb)] - uc).transpose() / d.squaredNorm();
    }
    const Mat3 g = inv_moment_[static_cast<std::size_t>(c)] * rhs;  // column i = grad u_i
    grad_[static_cast<std::size_t>(c)] = g.transpose();
  }
}

Vec3 VelocityInterpolator::at(const Vec3& x, Index host) const {
  const auto h = static_cast<std::size_t>(host);
  if (kind_ == InterpolationKind::host_cell) return u_[h];
  if (kind_ == InterpolationKind::mls) {
    return anchor_.empty() ? mls_->at(x, host, u_) : mls_->at(x, host, u_) + anchor_[h];
  }
  return u_[h] + grad_[h] * (x - mesh_->cell_centroid(host));
}

}  // namespace frazil::coupling
