#pragma once
/// The spatial index of a patch's points (the only place nanoflann is seen).
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "core/predicates.h"
#include "core/vec3.h"

namespace sdmesh::detail {

/// A static k-d tree over 2D (Point = Vec2: the plane mesher's fallback for points
/// too clumped for its grid) or 3D points (Vec3: the surface mesher's); queries
/// return point indices. Thread safety: concurrent queries on one index are safe.
template <class Point>
class PointIndex {
 public:
  /// Builds the tree over points (kept by reference: it must outlive the index).
  explicit PointIndex(const std::vector<Point>& points);
  ~PointIndex();
  PointIndex(const PointIndex&) = delete;
  PointIndex& operator=(const PointIndex&) = delete;

  /// Appends to out the indices of all points whose distance to center is below
  /// radius (floating-point test; callers inflate radius where exactness matters).
  /// O(log n + k).
  void radius_query(const Point& center, double radius, std::vector<std::uint32_t>& out) const;
  /// The k nearest points to center, nearest first (fewer when there are fewer).
  void nearest(const Point& center, std::size_t k, std::vector<std::uint32_t>& out) const;

  /// Permutes points (the very vector the index was built over) into the tree's
  /// leaf order, so that a query reads neighbouring memory; returns new -> old
  /// index. Later queries return new indices. O(n).
  std::vector<std::uint32_t> reorder_to_tree(std::vector<Point>& points);
  /// The point indices in the tree's leaf order (neighbours in space end up near
  /// each other); the points stay where they are. O(n).
  std::vector<std::uint32_t> leaf_order() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

using PointIndex2 = PointIndex<Vec2>;
using PointIndex3 = PointIndex<Vec3>;
extern template class PointIndex<Vec2>;
extern template class PointIndex<Vec3>;

}  // namespace sdmesh::detail
