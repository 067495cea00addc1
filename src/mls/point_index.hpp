#pragma once
// k-nearest-neighbour and radius search over a fixed point cloud (nanoflann kd-tree,
// L2 metric in 2 or 3 coordinates; z is ignored in 2D). The tree is built once; all
// queries are const and thread-safe. The points must outlive the index.

#include <memory>
#include <span>
#include <vector>

#include "core/types.hpp"

namespace frazil::mls {

class PointIndex {
 public:
  PointIndex(int dim, std::span<const Vec3> points);
  ~PointIndex();
  PointIndex(PointIndex&&) noexcept;
  PointIndex& operator=(PointIndex&&) noexcept;
  PointIndex(const PointIndex&) = delete;
  PointIndex& operator=(const PointIndex&) = delete;

  int dim() const { return dim_; }
  Index size() const { return static_cast<Index>(points_.size()); }
  std::span<const Vec3> points() const { return points_; }

  // The min(k, size()) nearest points to q, closest first: ids and squared distances
  // (each of length ≥ k). Returns the number found.
  Index knn(const Vec3& q, Index k, Index* ids, Real* dist2) const;

  // All points with |x − q| ≤ radius, closest first (replaces the contents of ids).
  void within(const Vec3& q, Real radius, std::vector<Index>& ids) const;

 private:
  struct Tree;
  int dim_;
  std::span<const Vec3> points_;
  std::unique_ptr<Tree> tree_;
};

}  // namespace frazil::mls
