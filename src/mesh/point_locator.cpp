// Point location by kd-tree guess, exact point-in-cell test and face-plane walk
// (see point_locator.hpp for the algorithm and references).

#include "mesh/point_locator.hpp"

#include <nanoflann.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace frazil::mesh {

namespace {

constexpr Real kRelTol = 1e-9;
constexpr std::size_t kFallbackNeighbours = 32;

struct CentroidCloud {
  const Mesh* mesh;
  std::size_t kdtree_get_point_count() const { return static_cast<std::size_t>(mesh->n_cells()); }
  Real kdtree_get_pt(std::size_t i, std::size_t d) const {
    return mesh->cell_centroid(static_cast<Index>(i))[static_cast<Eigen::Index>(d)];
  }
  template <class Box>
  bool kdtree_get_bbox(Box&) const {
    return false;
  }
};

using KdTree =
    nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<Real, CentroidCloud>,
                                        CentroidCloud, -1, std::uint32_t>;

// Outward unit normal of face f seen from cell c.
inline Vec3 outward_normal(const Mesh& m, Index f, Index c) {
  const Vec3 n = m.face_area_vector(f) / m.face_area(f);
  return m.owner(f) == c ? n : Vec3(-n);
}

}  // namespace

struct PointLocator::Tree {
  CentroidCloud cloud;
  KdTree index;
  Tree(const Mesh& m, int dim)
      : cloud{&m}, index(dim, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(10)) {}
};

PointLocator::PointLocator(const Mesh& mesh) : mesh_(&mesh) {
  tree_ = std::make_unique<Tree>(mesh, mesh.dim());
  const Index nc = mesh.n_cells();
  plane_test_.assign(static_cast<std::size_t>(nc), 1);
  tol_.resize(static_cast<std::size_t>(nc));
#pragma omp parallel for schedule(static)
  for (Index c = 0; c < nc; ++c) {
    const Real h = std::pow(mesh.cell_volume(c), 1.0 / mesh.dim());
    tol_[c] = kRelTol * h;
    const auto cp = mesh.cell_points(c);
    for (Index f : mesh.cell_faces(c)) {
      const Vec3 n = outward_normal(mesh, f, c);
      const Vec3& xf = mesh.face_centroid(f);
      for (Index p : cp) {
        if ((mesh.points()[p] - xf).dot(n) > tol_[c]) plane_test_[c] = 0;
      }
      for (Index p : mesh.face_points(f)) {
        if (std::abs((mesh.points()[p] - xf).dot(n)) > tol_[c]) plane_test_[c] = 0;
      }
    }
  }
  // A walk crosses about |x - x_start| / h cells; 8 N^(1/dim) covers a straight path through a
  // mesh of moderate aspect ratio. Longer walks (or cycles) fall back to the tree.
  max_steps_ =
      64 + 8 * static_cast<Index>(std::ceil(std::pow(static_cast<Real>(nc), 1.0 / mesh.dim())));
}

PointLocator::~PointLocator() = default;
PointLocator::PointLocator(PointLocator&&) noexcept = default;
PointLocator& PointLocator::operator=(PointLocator&&) noexcept = default;

Index PointLocator::nearest_cell(const Vec3& x) const {
  std::uint32_t idx = 0;
  Real d2 = 0;
  tree_->index.knnSearch(x.data(), 1, &idx, &d2);
  return static_cast<Index>(idx);
}

bool PointLocator::winding_inside(Index c, const Vec3& x) const {
  const Mesh& m = *mesh_;
  const auto& pts = m.points();
  Real total = 0.0;
  if (m.dim() == 2) {
    for (Index f : m.cell_faces(c)) {
      const auto fp = m.face_points(f);
      Vec3 a = pts[fp[0]] - x;
      Vec3 b = pts[fp[1]] - x;
      if (m.owner(f) != c) std::swap(a, b);
      total += std::atan2(a.x() * b.y() - a.y() * b.x(), a.x() * b.x() + a.y() * b.y());
    }
    return total >= (1.0 - 1e-9) * std::numbers::pi;  // winding >= 1/2
  }
  for (Index f : m.cell_faces(c)) {
    const auto fp = m.face_points(f);
    const bool own = m.owner(f) == c;
    Vec3 centre = Vec3::Zero();
    for (Index p : fp) centre += pts[p];
    centre /= static_cast<Real>(fp.size());
    const std::size_t n = fp.size();
    for (std::size_t i = 0; i < n; ++i) {
      Vec3 a = centre - x;
      Vec3 b = pts[fp[i]] - x;
      Vec3 cc = pts[fp[(i + 1) % n]] - x;
      if (n == 3) {
        if (i > 0) break;
        a = pts[fp[0]] - x;
        b = pts[fp[1]] - x;
        cc = pts[fp[2]] - x;
      }
      if (!own) std::swap(b, cc);
      const Real la = a.norm(), lb = b.norm(), lc = cc.norm();
      const Real num = a.dot(b.cross(cc));
      const Real den = la * lb * lc + a.dot(b) * lc + a.dot(cc) * lb + b.dot(cc) * la;
      total += 2.0 * std::atan2(num, den);
    }
  }
  return total >= (1.0 - 1e-9) * 2.0 * std::numbers::pi;  // winding >= 1/2
}

bool PointLocator::contains(Index c, const Vec3& x) const {
  const Mesh& m = *mesh_;
  if (!plane_test_[c]) return winding_inside(c, x);
  for (Index f : m.cell_faces(c)) {
    if ((x - m.face_centroid(f)).dot(outward_normal(m, f, c)) > tol_[c]) return false;
  }
  return true;
}

Index PointLocator::locate_by_tree(const Vec3& x) const {
  // Exact test on the nearest few centroids first, then on more (the containing cell's
  // centroid is not always the nearest on stretched or skewed cells).
  std::array<std::uint32_t, kFallbackNeighbours> idx{};
  std::array<Real, kFallbackNeighbours> d2{};
  std::size_t tested = 0;
  for (std::size_t k : {std::size_t{8}, kFallbackNeighbours}) {
    k = std::min(k, static_cast<std::size_t>(mesh_->n_cells()));
    const std::size_t found = tree_->index.knnSearch(x.data(), k, idx.data(), d2.data());
    for (std::size_t i = tested; i < found; ++i) {
      if (contains(static_cast<Index>(idx[i]), x)) return static_cast<Index>(idx[i]);
    }
    tested = found;
  }
  return kInvalidIndex;
}

Index PointLocator::walk(const Vec3& x, Index start, Index* exit_face) const {
  const Mesh& m = *mesh_;
  Index c = start;
  for (Index step = 0; step < max_steps_; ++step) {
    // In a non-convex cell a violated face plane does not mean the point is outside.
    if (!plane_test_[c] && winding_inside(c, x)) return c;
    Index worst = kInvalidIndex;
    Real worst_violation = tol_[c];
    for (Index f : m.cell_faces(c)) {
      const Real v = (x - m.face_centroid(f)).dot(outward_normal(m, f, c));
      if (v > worst_violation) {
        worst_violation = v;
        worst = f;
      }
    }
    if (worst == kInvalidIndex) {
      // Inside every face plane: inside a convex cell; for a non-convex one (already tested
      // above) the walk is stuck and the caller falls back to the tree.
      return plane_test_[c] ? c : kInvalidIndex;
    }
    if (m.is_boundary_face(worst)) {
      if (exit_face) *exit_face = worst;
      return kInvalidIndex;
    }
    c = m.owner(worst) == c ? m.neighbour(worst) : m.owner(worst);
  }
  return kInvalidIndex;
}

Index PointLocator::locate_from(const Vec3& x, Index hint_cell, Index* exit_face) const {
  if (exit_face) *exit_face = kInvalidIndex;
  const bool hinted = hint_cell >= 0 && hint_cell < mesh_->n_cells();
  const Index start = hinted ? hint_cell : nearest_cell(x);
  Index exit = kInvalidIndex;
  Index c = walk(x, start, &exit);
  if (c != kInvalidIndex) return c;
  // The walk left through a boundary face or got stuck: walk again from the tree's guess
  // (short, unless x is outside), then test the nearest cells exactly.
  if (hinted) {
    const Index nearest = nearest_cell(x);
    if (nearest != start) {
      Index exit2 = kInvalidIndex;
      c = walk(x, nearest, &exit2);
      if (c != kInvalidIndex) return c;
      if (exit == kInvalidIndex) exit = exit2;
    }
  }
  c = locate_by_tree(x);
  if (c == kInvalidIndex && exit_face) *exit_face = exit;
  return c;
}

Index PointLocator::locate(const Vec3& x) const {
  return locate_from(x, kInvalidIndex, nullptr);
}

}  // namespace frazil::mesh
