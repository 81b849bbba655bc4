#pragma once
/// The spatial index of a patch's points (the only place nanoflann is seen).
#include <cstdint>
#include <memory>
#include <vector>

#include "core/predicates.h"
#include "core/vec3.h"

namespace sdmesh::detail {

/// A static k-d tree over 2D points; queries return point indices.
/// Thread safety: concurrent queries on one index are safe.
class PointIndex2 {
 public:
  /// Builds the tree over points (kept by reference: it must outlive the index).
  explicit PointIndex2(const std::vector<Vec2>& points);
  ~PointIndex2();
  PointIndex2(const PointIndex2&) = delete;
  PointIndex2& operator=(const PointIndex2&) = delete;

  /// Appends to out the indices of all points whose distance to center is below
  /// radius (floating-point test; callers inflate radius where exactness matters).
  /// O(log n + k).
  void radius_query(const Vec2& center, double radius, std::vector<std::uint32_t>& out) const;

  /// Permutes points (the very vector the index was built over) into the tree's
  /// leaf order, so that a query reads neighbouring memory; returns new -> old
  /// index. Later queries return new indices. O(n).
  std::vector<std::uint32_t> reorder_to_tree(std::vector<Vec2>& points);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// A static k-d tree over 3D points (the surface mesher's candidate source).
class PointIndex3 {
 public:
  /// Builds the tree over points (kept by reference: it must outlive the index).
  explicit PointIndex3(const std::vector<Vec3>& points);
  ~PointIndex3();
  PointIndex3(const PointIndex3&) = delete;
  PointIndex3& operator=(const PointIndex3&) = delete;

  /// Appends the indices of all points closer than radius to center. O(log n + k).
  void radius_query(const Vec3& center, double radius, std::vector<std::uint32_t>& out) const;
  /// The k nearest points to center, nearest first (fewer when there are fewer).
  void nearest(const Vec3& center, std::size_t k, std::vector<std::uint32_t>& out) const;

  /// As PointIndex2::reorder_to_tree: points into leaf order, returns new -> old.
  std::vector<std::uint32_t> reorder_to_tree(std::vector<Vec3>& points);
  /// The point indices in the tree's leaf order (neighbours in space end up near
  /// each other); the points stay where they are. O(n).
  std::vector<std::uint32_t> leaf_order() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace sdmesh::detail
