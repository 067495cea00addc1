#include "mls/point_index.hpp"

#include <string>
#include <utility>

#include <nanoflann.hpp>

#include "core/error.hpp"

namespace frazil::mls {
namespace {

struct CloudAdaptor {
  std::span<const Vec3> pts;
  std::size_t kdtree_get_point_count() const { return pts.size(); }
  Real kdtree_get_pt(std::size_t i, std::size_t d) const { return pts[i][static_cast<int>(d)]; }
  template <class Box>
  bool kdtree_get_bbox(Box&) const {
    return false;
  }
};

using KdTree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<Real, CloudAdaptor>,
                                                   CloudAdaptor, -1, Index>;

}  // namespace

struct PointIndex::Tree {
  CloudAdaptor adaptor;
  KdTree tree;
  Tree(int dim, std::span<const Vec3> pts)
      : adaptor{pts}, tree(dim, adaptor, nanoflann::KDTreeSingleIndexAdaptorParams(10)) {
    tree.buildIndex();
  }
};

PointIndex::PointIndex(int dim, std::span<const Vec3> points) : dim_(dim), points_(points) {
  if (dim != 2 && dim != 3) {
    throw InputError("mls: point index needs dim 2 or 3, got " + std::to_string(dim));
  }
  if (!points.empty()) tree_ = std::make_unique<Tree>(dim, points);
}

PointIndex::~PointIndex() = default;
PointIndex::PointIndex(PointIndex&&) noexcept = default;
PointIndex& PointIndex::operator=(PointIndex&&) noexcept = default;

Index PointIndex::knn(const Vec3& q, Index k, Index* ids, Real* dist2) const {
  if (!tree_ || k <= 0) return 0;
  return static_cast<Index>(
      tree_->tree.knnSearch(q.data(), static_cast<std::size_t>(k), ids, dist2));
}

void PointIndex::within(const Vec3& q, Real radius, std::vector<Index>& ids) const {
  ids.clear();
  if (!tree_) return;
  std::vector<std::pair<Index, Real>> found;
  tree_->tree.radiusSearch(q.data(), radius * radius, found, nanoflann::SearchParams(32, 0, true));
  ids.reserve(found.size());
  for (const auto& f : found) ids.push_back(f.first);
}

}  // namespace frazil::mls
