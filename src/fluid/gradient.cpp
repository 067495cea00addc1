#include "fluid/gradient.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.hpp"

namespace frazil::fluid {

namespace {

using MatX = Eigen::MatrixXd;

// Quadratic monomials r_a r_b (a <= b) of the first `dim` coordinates.
int n_quadratic(int dim) {
  return dim * (dim + 1) / 2;
}
void quadratic_terms(const Vec3& r, int dim, Real* out) {
  int k = 0;
  for (int a = 0; a < dim; ++a) {
    for (int b = a; b < dim; ++b) out[k++] = r[a] * r[b];
  }
}

// Linear fit: coefficients ginv r_j w_j (empty on a degenerate stencil).
bool linear_coefficients(const std::vector<Vec3>& r, int dim, std::vector<Vec3>& coeff) {
  Mat3 g = Mat3::Zero();
  for (const Vec3& rj : r) g += (rj * rj.transpose()) / rj.squaredNorm();
  if (dim == 2) g(2, 2) = 1.0;
  Eigen::FullPivLU<Mat3> lu(g);
  if (lu.rank() < 3) return false;
  const Mat3 ginv = lu.inverse();
  coeff.clear();
  for (const Vec3& rj : r) coeff.push_back(ginv * rj / rj.squaredNorm());
  return true;
}

// Largest response of the linear fit to a quadratic field, relative to h: 0 on a symmetric
// stencil (interior uniform quads), O(1) on one-sided or skewed stencils.
Real quadratic_defect(const std::vector<Vec3>& r, const std::vector<Vec3>& coeff, int dim, Real h) {
  Real worst = 0.0;
  std::array<Real, 6> q{};
  for (int k = 0; k < n_quadratic(dim); ++k) {
    Vec3 gk = Vec3::Zero();
    for (std::size_t j = 0; j < r.size(); ++j) {
      quadratic_terms(r[j], dim, q.data());
      gk += coeff[j] * q[static_cast<std::size_t>(k)];
    }
    worst = std::max(worst, gk.norm() / h);
  }
  return worst;
}

// Quadratic fit: weighted least squares for (grad, Hessian monomials), w_j = 1/|r_j|^2, columns
// scaled by h for conditioning. Returns false when the stencil cannot carry a quadratic.
bool quadratic_coefficients(const std::vector<Vec3>& r, int dim, Real h, std::vector<Vec3>& coeff) {
  const int nq = n_quadratic(dim);
  const int nu = dim + nq;
  const auto m = static_cast<Eigen::Index>(r.size());
  if (m < nu + 1) return false;
  MatX a(m, nu);
  std::array<Real, 6> q{};
  for (Eigen::Index j = 0; j < m; ++j) {
    const Vec3& rj = r[static_cast<std::size_t>(j)];
    const Real sw = 1.0 / rj.norm() * h;  // sqrt(w) scaled to O(1)
    for (int d = 0; d < dim; ++d) a(j, d) = sw * rj[d] / h;
    quadratic_terms(rj, dim, q.data());
    for (int k = 0; k < nq; ++k) a(j, dim + k) = sw * q[static_cast<std::size_t>(k)] / (h * h);
  }
  Eigen::ColPivHouseholderQR<MatX> qr(a);
  qr.setThreshold(1e-10);
  if (qr.rank() < nu) return false;
  // Pseudo-inverse x = P R^-1 Q1^T b, Q1 the first nu columns of Q: O(m nu^2), where solving for
  // the m x m identity cost O(m^2 nu) and dominated the set-up of tetrahedral meshes.
  const MatX q1 = qr.householderQ() * MatX::Identity(m, nu);
  const MatX r_inv_q1t =
      qr.matrixR().topLeftCorner(nu, nu).triangularView<Eigen::Upper>().solve(q1.transpose());
  const MatX pinv = qr.colsPermutation() * r_inv_q1t;
  coeff.assign(r.size(), Vec3::Zero());
  for (Eigen::Index j = 0; j < m; ++j) {
    const Real sw = 1.0 / r[static_cast<std::size_t>(j)].norm() * h;
    for (int d = 0; d < dim; ++d) coeff[static_cast<std::size_t>(j)][d] = pinv(d, j) * sw / h;
  }
  return true;
}

}  // namespace

LeastSquaresGradient::LeastSquaresGradient(const mesh::Mesh& mesh,
                                           const std::vector<unsigned char>& dirichlet)
    : mesh_(&mesh) {
  const Index nc = mesh.n_cells();
  const Index ni = mesh.n_internal_faces();
  const int dim = mesh.dim();
  // point -> cells
  std::vector<Index> pc_offset(static_cast<std::size_t>(mesh.n_points()) + 1, 0);
  for (Index c = 0; c < nc; ++c) {
    for (const Index q : mesh.cell_points(c)) ++pc_offset[static_cast<std::size_t>(q) + 1];
  }
  for (Index q = 0; q < mesh.n_points(); ++q) pc_offset[q + 1] += pc_offset[q];
  std::vector<Index> pc(static_cast<std::size_t>(pc_offset.back()));
  {
    std::vector<Index> fill(pc_offset.begin(), pc_offset.end() - 1);
    for (Index c = 0; c < nc; ++c) {
      for (const Index q : mesh.cell_points(c)) pc[static_cast<std::size_t>(fill[q]++)] = c;
    }
  }
  auto ring = [&](Index c, std::vector<Index>& out) {  // vertex neighbours of c (without c)
    for (const Index q : mesh.cell_points(c)) {
      for (Index k = pc_offset[q]; k < pc_offset[q + 1]; ++k) {
        if (pc[k] != c) out.push_back(pc[k]);
      }
    }
  };
  // Sorted, without repeats. The two-ring lists of tetrahedra hold thousands of entries for a
  // few hundred cells: marking drops the repeats before the sort.
  std::vector<unsigned char> seen(static_cast<std::size_t>(std::max<Index>(nc, mesh.n_faces())), 0);
  auto unique = [&seen](std::vector<Index>& v) {
    std::size_t kept = 0;
    for (const Index x : v) {
      auto& s = seen[static_cast<std::size_t>(x)];
      if (s == 0) {
        s = 1;
        v[kept++] = x;
      }
    }
    v.resize(kept);
    for (const Index x : v) seen[static_cast<std::size_t>(x)] = 0;
    std::sort(v.begin(), v.end());
  };
  auto add_dirichlet_faces = [&](Index c, std::vector<Index>& faces) {
    for (const Index f : mesh.cell_faces(c)) {
      if (f >= ni && dirichlet[static_cast<std::size_t>(f - ni)] != 0) faces.push_back(f);
    }
  };
  offset_.assign(1, 0);
  // Alternates (one-ring linear fits of the two-ring cells), appended after the main entries.
  std::vector<Index> alt_cell, alt_source;
  std::vector<Vec3> alt_coeff;
  std::vector<Index> cells, faces, second;
  std::vector<Vec3> r, coeff;
  for (Index c = 0; c < nc; ++c) {
    const Vec3& xc = mesh.cell_centroid(c);
    cells.clear();
    faces.clear();
    ring(c, cells);
    unique(cells);
    add_dirichlet_faces(c, faces);
    auto collect = [&]() {
      r.clear();
      for (const Index n : cells) r.push_back(mesh.cell_centroid(n) - xc);
      for (const Index f : faces) r.push_back(mesh.face_centroid(f) - xc);
    };
    collect();
    if (!linear_coefficients(r, dim, coeff)) {
      throw InputError("fluid gradient: least-squares stencil of cell " + std::to_string(c) +
                       " is degenerate (" + std::to_string(r.size()) + " points)");
    }
    Real h = 0.0;
    for (const Vec3& rj : r) h = std::max(h, rj.norm());
    if (quadratic_defect(r, coeff, dim, h) > 1e-8) {
      // One-sided or skewed stencil: quadratic fit over two rings (and their Dirichlet faces).
      second = cells;
      for (const Index n : cells) {
        ring(n, second);
        add_dirichlet_faces(n, faces);
      }
      second.erase(std::remove(second.begin(), second.end(), c), second.end());
      unique(second);
      unique(faces);
      std::swap(cells, second);
      collect();
      std::vector<Vec3> qcoeff;
      h = 0.0;
      for (const Vec3& rj : r) h = std::max(h, rj.norm());
      if (quadratic_coefficients(r, dim, h, qcoeff)) {
        for (const Index n : second) alt_source.push_back(n);  // second: the one ring now
        for (const Index f : mesh.cell_faces(c)) {
          if (f >= ni && dirichlet[static_cast<std::size_t>(f - ni)] != 0)
            alt_source.push_back(-(f - ni) - 1);
        }
        alt_coeff.insert(alt_coeff.end(), coeff.begin(), coeff.end());
        alt_cell.resize(alt_source.size(), c);
        coeff = std::move(qcoeff);
      } else {  // fall back to the linear fit on the one-ring stencil
        std::swap(cells, second);
        faces.clear();
        add_dirichlet_faces(c, faces);
        collect();
        linear_coefficients(r, dim, coeff);
      }
    }
    for (const Index n : cells) source_.push_back(n);
    for (const Index f : faces) source_.push_back(-(f - ni) - 1);
    coeff_.insert(coeff_.end(), coeff.begin(), coeff.end());
    offset_.push_back(static_cast<Index>(source_.size()));
  }
  // alt_offset_[c] .. alt_offset_[c + 1]: cell c's alternate entries (alt_cell is sorted by c).
  alt_offset_.assign(static_cast<std::size_t>(nc) + 1, 0);
  for (const Index c : alt_cell) ++alt_offset_[static_cast<std::size_t>(c) + 1];
  alt_offset_[0] = offset_.back();
  for (Index c = 0; c < nc; ++c) alt_offset_[c + 1] += alt_offset_[c];
  source_.insert(source_.end(), alt_source.begin(), alt_source.end());
  coeff_.insert(coeff_.end(), alt_coeff.begin(), alt_coeff.end());
}

void LeastSquaresGradient::set_entry_scale(std::vector<Real> theta) {
  scale_ = std::move(theta);
  use_alt_.clear();
  if (scale_.empty()) return;
  const auto nc = static_cast<Index>(offset_.size()) - 1;
  for (Index c = 0; c < nc; ++c) {
    if (alt_offset_[c + 1] == alt_offset_[c]) continue;
    bool jump = false;
    for (Index k = offset_[c]; k < offset_[c + 1] && !jump; ++k) jump = scale_[k] != 1.0;
    if (!jump) continue;
    if (use_alt_.empty()) use_alt_.assign(static_cast<std::size_t>(nc), 0);
    use_alt_[c] = 1;
  }
  refit_.clear();
  const Index ni = mesh_->n_internal_faces();
  const int dim = mesh_->dim();
  for (Index c = 0; c < nc; ++c) {
    // Only one-ring linear fits are refitted: cells without an alternate, or using it.
    const bool alt = uses_alternate(c);
    if (!alt && alt_offset_[c + 1] != alt_offset_[c]) continue;
    const Index begin = alt ? alt_offset_[c] : offset_[c];
    const Index end = alt ? alt_offset_[c + 1] : offset_[c + 1];
    bool clear_side = false;
    for (Index k = begin; k < end && !clear_side; ++k) clear_side = scale_[k] < 1.0;
    if (!clear_side) continue;
    const Vec3& xc = mesh_->cell_centroid(c);
    auto offset_of = [&](Index k) {
      const Index s = source_[k];
      return Vec3((s >= 0 ? mesh_->cell_centroid(s) : mesh_->face_centroid(ni + (-s - 1))) - xc);
    };
    Mat3 g = Mat3::Zero();
    for (Index k = begin; k < end; ++k) {
      const Vec3 r = offset_of(k);
      g += std::min(1.0, scale_[k]) * (r * r.transpose()) / r.squaredNorm();
    }
    if (dim == 2) g(2, 2) = 1.0;
    Eigen::FullPivLU<Mat3> lu(g);
    lu.setThreshold(1e-6);
    if (lu.rank() < 3) continue;  // no one-sided fit: keep the plain weights
    const Mat3 ginv = lu.inverse();
    if (refit_.empty()) refit_ = coeff_;
    for (Index k = begin; k < end; ++k) {
      const Vec3 r = offset_of(k);
      refit_[k] = std::min(1.0, scale_[k]) * (ginv * r) / r.squaredNorm();
    }
  }
}

void LeastSquaresGradient::apply(std::span<const Real> cell_values,
                                 std::span<const Real> boundary_values,
                                 std::span<Vec3> grad) const {
  const auto nc = static_cast<Index>(offset_.size()) - 1;
  const bool scaled = !scale_.empty();
  const std::span<const Vec3> coeff = active_coeff();
#pragma omp parallel for schedule(static) if (nc > 50000)
  for (Index c = 0; c < nc; ++c) {
    const Real phi = cell_values[c];
    const bool alt = uses_alternate(c);
    const Index begin = alt ? alt_offset_[c] : offset_[c];
    const Index end = alt ? alt_offset_[c + 1] : offset_[c + 1];
    Vec3 g = Vec3::Zero();
    for (Index k = begin; k < end; ++k) {
      const Index s = source_[k];
      const Real other =
          s >= 0 ? cell_values[s] : boundary_values[static_cast<std::size_t>(-s - 1)];
      g += coeff[k] * ((scaled ? scale_[k] : 1.0) * (other - phi));
    }
    grad[c] = g;
  }
}

Vec3 boundary_face_gradient(const mesh::Mesh& mesh, const FvGeometry& geom, Index f,
                            std::span<const Real> cell_values, std::span<const Vec3> grad,
                            Real boundary_value) {
  const Index P = mesh.owner(f);
  const Index ni = mesh.n_internal_faces();
  const int dim = mesh.dim();
  const Vec3& xp = mesh.cell_centroid(P);
  // Face neighbours of P and theirs (corner cells may have a single face neighbour).
  auto face_neighbours = [&](Index c, std::vector<Index>& out) {
    for (const Index k : mesh.cell_faces(c)) {
      if (k < ni) out.push_back(mesh.owner(k) == c ? mesh.neighbour(k) : mesh.owner(k));
    }
  };
  std::vector<Index> near;
  face_neighbours(P, near);
  const std::size_t first = near.size();
  for (std::size_t k = 0; k < first; ++k) face_neighbours(near[k], near);
  std::sort(near.begin(), near.end());
  near.erase(std::unique(near.begin(), near.end()), near.end());
  Mat3 rr = Mat3::Zero(), gr = Mat3::Zero();
  int n = 0;
  for (const Index N : near) {
    if (N == P) continue;
    const Vec3 r = mesh.cell_centroid(N) - xp;
    const Real w = 1.0 / r.squaredNorm();
    rr += w * r * r.transpose();
    gr += w * (grad[N] - grad[P]) * r.transpose();
    ++n;
  }
  Mat3 hess = Mat3::Zero();  // first-order Hessian estimate (enough: it multiplies O(h))
  if (dim == 2) rr(2, 2) = 1.0;
  Eigen::FullPivLU<Mat3> lu(rr);
  if (n >= dim && lu.rank() == 3) hess = gr * lu.inverse();
  const Vec3 nrm = mesh.face_area_vector(f).normalized();
  const Vec3& r = geom.r_owner[f];
  const Real delta = r.dot(nrm);
  const Vec3 rt = r - delta * nrm;  // x_P' = x_f - delta n is the foot of the normal line
  const Real phi_foot = cell_values[P] + grad[P].dot(rt) + 0.5 * rt.dot(hess * rt);
  const Vec3 g_foot = grad[P] + hess * rt;
  const Real dn = 2.0 * (boundary_value - phi_foot) / delta - g_foot.dot(nrm);
  const Vec3 g = grad[P] + hess * r;  // extrapolated to x_f
  return g + nrm * (dn - g.dot(nrm));
}

}  // namespace frazil::fluid
