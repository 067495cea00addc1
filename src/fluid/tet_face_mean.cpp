#include "fluid/tet_face_mean.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>

namespace frazil::fluid {

namespace {

using MatX = Eigen::MatrixXd;

// Exact second moment (times the size) of a simplex about x0: size/denom sum_k (v_k - c)(v_k - c)^T
// about its centroid c (denom 12 for a triangle, 20 for a tetrahedron), shifted to x0.
template <std::size_t K>
Mat3 simplex_moment(const std::array<Vec3, K>& v, Real size, Real denom, const Vec3& x0) {
  Vec3 c = Vec3::Zero();
  for (const Vec3& x : v) c += x;
  c /= static_cast<Real>(K);
  Mat3 m = Mat3::Zero();
  for (const Vec3& x : v) m += (x - c) * (x - c).transpose();
  return size / denom * m + size * (c - x0) * (c - x0).transpose();
}

Vec3 mean_point(const mesh::Mesh& mesh, std::span<const Index> pts) {
  Vec3 c = Vec3::Zero();
  for (const Index q : pts) c += mesh.points()[q];
  return c / static_cast<Real>(pts.size());
}

}  // namespace

Mat3 face_second_moment(const mesh::Mesh& mesh, Index f) {
  const auto fp = mesh.face_points(f);
  const auto& x = mesh.points();
  const Vec3& xf = mesh.face_centroid(f);
  Mat3 m = Mat3::Zero();
  Real area = 0.0;
  auto add = [&](const Vec3& a, const Vec3& b, const Vec3& e) {
    const Real at = 0.5 * (b - a).cross(e - a).norm();
    m += simplex_moment<3>({a, b, e}, at, 12.0, xf);
    area += at;
  };
  if (fp.size() == 3) {
    add(x[fp[0]], x[fp[1]], x[fp[2]]);
  } else {
    const Vec3 c = mean_point(mesh, fp);
    for (std::size_t k = 0; k < fp.size(); ++k) add(c, x[fp[k]], x[fp[(k + 1) % fp.size()]]);
  }
  return area > 0.0 ? Mat3(m / area) : Mat3::Zero();
}

Mat3 cell_second_moment(const mesh::Mesh& mesh, Index c) {
  const auto& x = mesh.points();
  const Vec3& xc = mesh.cell_centroid(c);
  Mat3 m = Mat3::Zero();
  Real vol = 0.0;
  auto add = [&](const Vec3& a, const Vec3& b, const Vec3& d, const Vec3& e) {
    const Real vt = std::abs((b - a).dot((d - a).cross(e - a))) / 6.0;
    m += simplex_moment<4>({a, b, d, e}, vt, 20.0, xc);
    vol += vt;
  };
  const auto cp = mesh.cell_points(c);
  if (mesh.cell_type(c) == mesh::CellType::tetra) {
    add(x[cp[0]], x[cp[1]], x[cp[2]], x[cp[3]]);
  } else {
    Vec3 apex = Vec3::Zero();
    const auto faces = mesh.cell_faces(c);
    for (const Index f : faces) apex += mesh.face_centroid(f);
    apex /= static_cast<Real>(faces.size());
    for (const Index f : faces) {
      const auto fp = mesh.face_points(f);
      if (fp.size() == 3) {
        add(apex, x[fp[0]], x[fp[1]], x[fp[2]]);
        continue;
      }
      const Vec3 fc = mean_point(mesh, fp);
      for (std::size_t k = 0; k < fp.size(); ++k) {
        add(apex, fc, x[fp[k]], x[fp[(k + 1) % fp.size()]]);
      }
    }
  }
  return vol > 0.0 ? Mat3(m / vol) : Mat3::Zero();
}

TetFaceMean::TetFaceMean(const mesh::Mesh& mesh, const FvGeometry& geom,
                         const LeastSquaresGradient& stencil)
    : mesh_(&mesh) {
  if (mesh.dim() != 3) return;
  const Index ni = mesh.n_internal_faces();
  const Index nc = mesh.n_cells();
  auto is_tet = [&](Index c) { return mesh.cell_type(c) == mesh::CellType::tetra; };
  std::vector<unsigned char> needed(static_cast<std::size_t>(nc), 0);
  for (Index f = 0; f < ni; ++f) {
    if (is_tet(mesh.owner(f)) && is_tet(mesh.neighbour(f))) {
      faces_.push_back(f);
      needed[mesh.owner(f)] = needed[mesh.neighbour(f)] = 1;
    }
  }
  if (faces_.empty()) return;
  // Cell moments of every cell in a fitted stencil.
  const auto so = stencil.stencil_offset();
  const auto ss = stencil.stencil_source();
  std::vector<Mat3> cm(static_cast<std::size_t>(nc), Mat3::Zero());
  std::vector<unsigned char> have(static_cast<std::size_t>(nc), 0);
  auto moment = [&](Index c) -> const Mat3& {
    if (have[c] == 0) {
      cm[c] = cell_second_moment(mesh, c);
      have[c] = 1;
    }
    return cm[c];
  };
  for (std::size_t k = 0; k < faces_.size(); ++k) {
    const Index f = faces_[k];
    const Real w = geom.weight[f];
    weight_.push_back(w);
    skew_.push_back(geom.skew[f]);
    vcoeff_.push_back(geom.coeff[f]);
    vmoment_.push_back(moment(mesh.neighbour(f)) - moment(mesh.owner(f)));
    vmid_.push_back(mesh.face_centroid(f) - 0.5 * (mesh.cell_centroid(mesh.owner(f)) +
                                                   mesh.cell_centroid(mesh.neighbour(f))));
    vt_.push_back(geom.t_vec[f]);
    ve_.push_back(mesh.face_area_vector(f) - geom.t_vec[f]);
    d_.push_back(mesh.cell_centroid(mesh.neighbour(f)) - mesh.cell_centroid(mesh.owner(f)));
    // About x'_f = x_f - s (s the skewness offset): M_f + s s^T, the second-order part of the
    // skewness term (u(x_f) = u(x'_f) + grad u(x'_f) . s + 1/2 s^T H s).
    const Vec3& sk = geom.skew[f];
    moment_.push_back(face_second_moment(mesh, f) + sk * sk.transpose() -
                      w * moment(mesh.owner(f)) - (1.0 - w) * moment(mesh.neighbour(f)));
  }
  // Average-consistent quadratic fits (header), solved by the normal equations of the
  // column-scaled system (unknowns g h, c h^2 with h the stencil radius: O(1) entries).
  offset_.assign(1, 0);
  std::vector<Vec3> r;
  std::vector<Mat3> dm;
  for (Index c = 0; c < nc; ++c) {
    if (needed[c] == 0) continue;
    const Vec3& xc = mesh.cell_centroid(c);
    const Mat3& mc = moment(c);
    r.clear();
    dm.clear();
    for (Index k = so[c]; k < so[c + 1]; ++k) {
      const Index s = ss[k];
      if (s >= 0) {
        r.push_back(mesh.cell_centroid(s) - xc);
        dm.push_back(moment(s) - mc);
      } else {
        r.push_back(mesh.face_centroid(ni - s - 1) - xc);
        dm.push_back(-mc);
      }
    }
    const auto m = static_cast<Eigen::Index>(r.size());
    Real h = 0.0;
    for (const Vec3& rj : r) h = std::max(h, rj.norm());
    MatX a(m, 9);
    for (Eigen::Index j = 0; j < m; ++j) {
      const Vec3& rj = r[static_cast<std::size_t>(j)];
      const Mat3 q = rj * rj.transpose() + dm[static_cast<std::size_t>(j)];
      const Real sw = h / rj.norm();
      for (int d = 0; d < 3; ++d) a(j, d) = sw * rj[d] / h;
      const std::array<Real, 6> qs{q(0, 0), q(0, 1), q(0, 2), q(1, 1), q(1, 2), q(2, 2)};
      for (int k = 0; k < 6; ++k) a(j, 3 + k) = sw * qs[static_cast<std::size_t>(k)] / (h * h);
    }
    std::vector<std::array<Real, 9>> rows(r.size(), std::array<Real, 9>{});
    Eigen::ColPivHouseholderQR<MatX> qr(a);
    qr.setThreshold(1e-10);
    if (m >= 10 && qr.rank() == 9) {
      const MatX pinv = (a.transpose() * a).ldlt().solve(a.transpose());  // 9 x m
      for (Eigen::Index j = 0; j < m; ++j) {
        const Real sw = h / r[static_cast<std::size_t>(j)].norm();
        auto& row = rows[static_cast<std::size_t>(j)];
        // u_j - u_c = g . r + 1/2 sum_a H_aa q_aa + sum_{a<b} H_ab q_ab: diagonal H = 2 c.
        for (int k = 0; k < 6; ++k) {
          const Real diag = (k == 0 || k == 3 || k == 5) ? 2.0 : 1.0;
          row[static_cast<std::size_t>(k)] = diag * pinv(3 + k, j) * sw / (h * h);
        }
        for (int d = 0; d < 3; ++d) row[static_cast<std::size_t>(6 + d)] = pinv(d, j) * sw / h;
      }
    }
    cells_.push_back(c);
    for (Index k = so[c]; k < so[c + 1]; ++k) source_.push_back(ss[k]);
    coeff_.insert(coeff_.end(), rows.begin(), rows.end());
    offset_.push_back(static_cast<Index>(source_.size()));
  }
}

void TetFaceMean::fit(std::span<const Real> cell_values, std::span<const Real> boundary_values,
                      std::span<Vec3> grad, std::span<Mat3> hess) const {
  std::fill(hess.begin(), hess.end(), Mat3::Zero());
  std::fill(grad.begin(), grad.end(), Vec3::Zero());
  const auto n = static_cast<Index>(cells_.size());
#pragma omp parallel for schedule(static) if (n > 50000)
  for (Index k = 0; k < n; ++k) {
    const Index c = cells_[k];
    const Real phi = cell_values[c];
    std::array<Real, 9> hs{};
    for (Index e = offset_[k]; e < offset_[k + 1]; ++e) {
      const Index s = source_[e];
      const Real other =
          s >= 0 ? cell_values[s] : boundary_values[static_cast<std::size_t>(-s - 1)];
      const Real d = other - phi;
      for (std::size_t q = 0; q < 9; ++q) hs[q] += coeff_[e][q] * d;
    }
    Mat3& h = hess[c];
    h << hs[0], hs[1], hs[2], hs[1], hs[3], hs[4], hs[2], hs[4], hs[5];
    grad[c] = Vec3(hs[6], hs[7], hs[8]);
  }
}

TetFaceMean::FaceState TetFaceMean::face_state(std::size_t k, std::span<const Vec3> grad_ls,
                                               std::span<const Vec3> grad,
                                               std::span<const Mat3> hess) const {
  const Index f = faces_[k];
  const Index P = mesh_->owner(f), N = mesh_->neighbour(f);
  const Real w = weight_[k];
  return {f, w, Mat3(w * hess[P] + (1.0 - w) * hess[N]), Vec3(grad[P] - grad_ls[P]),
          Vec3(grad[N] - grad_ls[N])};
}

void TetFaceMean::add_face_terms(int component, std::span<const Vec3> grad_ls,
                                 std::span<const Vec3> grad, std::span<const Mat3> hess,
                                 std::span<Vec3> du) const {
  for (std::size_t k = 0; k < faces_.size(); ++k) {
    // Skewness and Hermite terms (rhie_chow.hpp) with the fitted instead of the least-squares
    // gradients: the difference of the two.
    const auto [f, w, hf, dp, dn] = face_state(k, grad_ls, grad, hess);
    const Real skew = (w * dp + (1.0 - w) * dn).dot(skew_[k]);
    const Real hermite = -0.5 * w * (1.0 - w) * (dn - dp).dot(d_[k]);
    du[f][component] += skew + hermite + 0.5 * hf.cwiseProduct(moment_[k]).sum();
  }
}

void TetFaceMean::add_viscous_terms(int component, std::span<const Vec3> grad_ls,
                                    std::span<const Vec3> grad, std::span<const Mat3> hess,
                                    bool transpose, std::span<Vec3> dv) const {
  for (std::size_t k = 0; k < faces_.size(); ++k) {
    const auto [f, w, hf, dp, dn] = face_state(k, grad_ls, grad, hess);
    const Real e_part =
        -0.5 * vcoeff_[k] * hf.cwiseProduct(vmoment_[k]).sum() + (hf * vmid_[k]).dot(ve_[k]);
    const Vec3 dg = w * dp + (1.0 - w) * dn + hf * skew_[k];
    dv[f][component] += e_part + dg.dot(vt_[k]);
    // Transpose term sum_j (d u_j / d x_i) S_j: this component's gradient enters every i.
    if (transpose) dv[f] += (ve_[k][component] + vt_[k][component]) * dg;
  }
}

}  // namespace frazil::fluid
