// Positions over a boundary patch for an injector (injection_site.hpp).

#include "coupling/injection_site.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <utility>
#include <variant>

#include "core/error.hpp"
#include "fluid/flat_patch.hpp"
#include "fluid/fluid_solver.hpp"

namespace frazil::coupling {

namespace {

// Normals and sides closer than this to a coordinate axis (rad) count as along it.
constexpr Real kAxisTolerance = 1e-9;

Vec3 closest_on_segment(const Vec3& x, const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a;
  const Real len2 = ab.squaredNorm();
  if (!(len2 > 0)) return a;
  const Real t = std::clamp((x - a).dot(ab) / len2, Real(0), Real(1));
  return a + t * ab;
}

// Closest point of triangle abc to x (Ericson, Real-Time Collision Detection, 2005, §5.1.5):
// the Voronoi region of x among the vertices, edges and face.
Vec3 closest_on_triangle(const Vec3& x, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = b - a, ac = c - a, ax = x - a;
  const Real d1 = ab.dot(ax), d2 = ac.dot(ax);
  if (d1 <= 0 && d2 <= 0) return a;
  const Vec3 bx = x - b;
  const Real d3 = ab.dot(bx), d4 = ac.dot(bx);
  if (d3 >= 0 && d4 <= d3) return b;
  const Real vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + (d1 / (d1 - d3)) * ab;
  const Vec3 cx = x - c;
  const Real d5 = ab.dot(cx), d6 = ac.dot(cx);
  if (d6 >= 0 && d5 <= d6) return c;
  const Real vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + (d2 / (d2 - d6)) * ac;
  const Real va = d3 * d6 - d5 * d4;
  if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0)
    return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
  const Real denom = va + vb + vc;
  if (!(denom > 0)) {  // degenerate triangle: its longest edge
    Vec3 best = closest_on_segment(x, a, b);
    for (const Vec3& q : {closest_on_segment(x, b, c), closest_on_segment(x, a, c)})
      if ((q - x).squaredNorm() < (best - x).squaredNorm()) best = q;
    return best;
  }
  const Real v = vb / denom, w = vc / denom;
  return a + v * ab + w * ac;
}

// The coordinate axis u lies along, or -1.
int axis_of(const Vec3& u) {
  for (int k = 0; k < 3; ++k) {
    const Vec3 e = Vec3::Unit(k);
    if (std::atan2(u.cross(e).norm(), std::abs(u.dot(e))) <= kAxisTolerance) return k;
  }
  return -1;
}

}  // namespace

InjectionSite::InjectionSite(const mesh::Mesh& mesh, std::string_view patch)
    : patch_(patch), dim_(mesh.dim()) {
  const mesh::Patch* found = mesh.find_patch(patch);
  if (found == nullptr) {
    std::string names;
    for (const mesh::Patch& p : mesh.patches()) names += (names.empty() ? "" : ", ") + p.name;
    throw InputError("injection: no patch named '" + patch_ + "' (patches: " + names + ")");
  }
  if (found->size == 0) throw InputError("injection: patch '" + patch_ + "' has no faces");
  build_pieces(mesh, found->start, found->size);
  if (!(area_ > 0)) throw InputError("injection: patch '" + patch_ + "' has zero area");
  build_rim(mesh, found->start, found->size);
  detect_slab(mesh);
}

void InjectionSite::build_pieces(const mesh::Mesh& mesh, Index start, Index size) {
  const auto& x = mesh.points();
  box_lo_ = Vec3::Constant(std::numeric_limits<Real>::max());
  box_hi_ = Vec3::Constant(-std::numeric_limits<Real>::max());
  for (Index f = start; f < start + size; ++f) {
    const Vec3 inward = -mesh.face_area_vector(f).normalized();
    const auto fp = mesh.face_points(f);
    for (const Index q : fp) {
      box_lo_ = box_lo_.cwiseMin(x[q]);
      box_hi_ = box_hi_.cwiseMax(x[q]);
    }
    if (dim_ == 2) {
      pieces_.push_back({x[fp[0]], x[fp[1]], Vec3::Zero(), inward});
      area_ += (x[fp[1]] - x[fp[0]]).norm();
      cumulative_.push_back(area_);
      continue;
    }
    Vec3 mean = Vec3::Zero();
    for (const Index q : fp) mean += x[q];
    mean /= static_cast<Real>(fp.size());
    for (std::size_t k = 0; k < fp.size(); ++k) {
      const Vec3& b = x[fp[k]];
      const Vec3& c = x[fp[(k + 1) % fp.size()]];
      pieces_.push_back({mean, b, c, inward});
      area_ += 0.5 * (b - mean).cross(c - mean).norm();
      cumulative_.push_back(area_);
    }
  }
}

// 2D: the points used by one face; 3D: the edges used by one face.
void InjectionSite::build_rim(const mesh::Mesh& mesh, Index start, Index size) {
  const auto& x = mesh.points();
  if (dim_ == 2) {
    std::map<Index, int> uses;
    for (Index f = start; f < start + size; ++f)
      for (const Index q : mesh.face_points(f)) ++uses[q];
    for (const auto& [q, n] : uses)
      if (n == 1) rim_points_.push_back(x[q]);
    return;
  }
  std::map<std::pair<Index, Index>, int> uses;
  for (Index f = start; f < start + size; ++f) {
    const auto fp = mesh.face_points(f);
    for (std::size_t k = 0; k < fp.size(); ++k) {
      const Index a = fp[k], b = fp[(k + 1) % fp.size()];
      ++uses[{std::min(a, b), std::max(a, b)}];
    }
  }
  for (const auto& [edge, n] : uses)
    if (n == 1) rim_edges_.emplace_back(x[edge.first], x[edge.second]);
}

void InjectionSite::detect_slab(const mesh::Mesh& mesh) {
  // Only flat patches of the two simple shapes qualify; anything else is sampled face by face.
  fluid::FlatPatch flat;
  try {
    flat = fluid::flat_patch(mesh, patch_, "injection");
    if (dim_ == 2) {
      fluid::patch_segment(mesh, flat, "injection");  // straight, without gaps
    } else {
      const fluid::PatchShape shape = fluid::disk_or_rectangle(mesh, flat, "injection");
      const auto* rect = std::get_if<fluid::PatchRectangle>(&shape);
      if (rect == nullptr || axis_of(rect->axis_a) < 0 || axis_of(rect->axis_b) < 0) return;
    }
  } catch (const InputError&) {
    return;
  }
  const int k = axis_of(flat.normal);
  if (k < 0 || k >= dim_) return;
  Slab s;
  s.normal_axis = k;
  s.sign = flat.normal[k] < 0 ? 1 : -1;  // inward = -outward
  // The extent from the patch's points; along the normal its outermost point.
  Real lo_k = std::numeric_limits<Real>::max(), hi_k = -lo_k;
  s.lo = Vec3::Constant(std::numeric_limits<Real>::max());
  s.hi = Vec3::Constant(-std::numeric_limits<Real>::max());
  for (Index f = flat.start; f < flat.start + flat.size; ++f)
    for (const Index q : mesh.face_points(f)) {
      const Vec3& p = mesh.points()[q];
      lo_k = std::min(lo_k, p[k]);
      hi_k = std::max(hi_k, p[k]);
      s.lo = s.lo.cwiseMin(p);
      s.hi = s.hi.cwiseMax(p);
    }
  s.x0 = s.sign > 0 ? lo_k : hi_k;
  slab_ = s;
}

Real InjectionSite::slab_width() const {
  if (!slab_) return std::numeric_limits<Real>::infinity();
  Real w = std::numeric_limits<Real>::infinity();
  for (int i = 0; i < dim_; ++i)
    if (i != slab_->normal_axis) w = std::min(w, slab_->hi[i] - slab_->lo[i]);
  return w;
}

std::optional<Vec3> InjectionSite::sample(Real r, Real depth, Random& rng) const {
  if (slab_) {
    // The original slab's draws and arithmetic: the normal coordinate, then the cross ones.
    const Slab& s = *slab_;
    Vec3 pos = Vec3::Zero();
    const int k = s.normal_axis;
    pos[k] = s.sign > 0 ? s.x0 + r + rng.uniform(0, depth) : s.x0 - r - rng.uniform(0, depth);
    for (int i = 0; i < dim_; ++i)
      if (i != k) pos[i] = rng.uniform(s.lo[i] + r, s.hi[i] - r);
    return pos;
  }
  const Real u = rng.uniform01() * area_;
  const auto it = std::upper_bound(cumulative_.begin(), cumulative_.end(), u);
  const Piece& piece = pieces_[std::min<std::size_t>(it - cumulative_.begin(), pieces_.size() - 1)];
  Vec3 on_patch;
  if (dim_ == 2) {
    on_patch = piece.a + rng.uniform01() * (piece.b - piece.a);
  } else {
    const Real s = std::sqrt(rng.uniform01()), t = rng.uniform01();
    on_patch = (1 - s) * piece.a + s * (1 - t) * piece.b + s * t * piece.c;
  }
  const Real offset = r + rng.uniform(0, depth);
  if (distance_to_rim(on_patch) < r) return std::nullopt;
  return on_patch + offset * piece.inward;
}

Real InjectionSite::inflow(const fluid::FluidSolver& fluid) const {
  return -fluid.flow_rate(patch_);
}

Real InjectionSite::distance_to_rim(const Vec3& x) const {
  Real d2 = std::numeric_limits<Real>::infinity();
  for (const Vec3& p : rim_points_) d2 = std::min(d2, (x - p).squaredNorm());
  for (const auto& [a, b] : rim_edges_)
    d2 = std::min(d2, (x - closest_on_segment(x, a, b)).squaredNorm());
  return std::sqrt(d2);
}

Real InjectionSite::distance_to_patch(const Vec3& x) const {
  Real d2 = std::numeric_limits<Real>::infinity();
  for (const Piece& p : pieces_) {
    const Vec3 q =
        dim_ == 2 ? closest_on_segment(x, p.a, p.b) : closest_on_triangle(x, p.a, p.b, p.c);
    d2 = std::min(d2, (x - q).squaredNorm());
  }
  return std::sqrt(d2);
}

bool InjectionSite::near_patch(const Vec3& x, Real d) const {
  const Vec3 outside = (box_lo_ - x).cwiseMax(x - box_hi_).cwiseMax(0.0);
  if (!(outside.norm() < d)) return false;
  return distance_to_patch(x) < d;
}

}  // namespace frazil::coupling
