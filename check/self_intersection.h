#pragma once
/// Triangles of a mesh that meet where they should not: validate()'s check that
/// the surface does not cross or touch itself (docs/algorithm3.md, "Checks").
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/predicates.h"
#include "core/vec3.h"

namespace sdmesh::detail {

class WorkTicker;  // check/blocks.h

/// What find_self_intersections() found.
struct SelfIntersections {
  std::size_t n_pairs = 0;                               ///< pairs that meet improperly
  std::vector<std::array<std::uint32_t, 2>> examples;    ///< the first few pairs, (lower, higher)
};

/// Where a pair of triangles stands in the order in which a scan of the grid's
/// hashed buckets, one after another, meets it: (bucket, lower triangle, cell,
/// higher triangle) of the cell holding the low corner of their boxes' overlap.
/// The examples are the first pairs in this order, however the pairs were found.
using PairRank = std::array<std::uint64_t, 4>;

/// Pairs that meet improperly, found in any order: their number and the
/// `limit` first by rank.
class RankedPairs {
 public:
  explicit RankedPairs(std::size_t limit = 20) : limit_(limit) {}
  void add(const PairRank& rank, std::uint32_t s, std::uint32_t t);
  /// Adds another set's pairs (disjoint from these).
  void merge(const RankedPairs& other);
  std::size_t size() const { return n_pairs_; }
  std::size_t limit() const { return limit_; }
  /// The result: the count and the first pairs, as (lower, higher), ascending.
  SelfIntersections result() const;

 private:
  std::size_t limit_;
  std::size_t n_pairs_ = 0;
  std::vector<std::pair<PairRank, std::array<std::uint32_t, 2>>> first_;  // ascending by rank
};

/// The uniform grid over the triangles' bounding boxes that finds the pairs of
/// triangles meeting improperly: cells about 1.5 mean box extents wide (coarser
/// while the triangles would need more than 8 cell entries each on average, which
/// bounds memory by O(T) on graded meshes), each triangle entered in every cell its
/// box covers, the entries sorted by cell (parallel radix sort, stable: within a cell
/// in triangle order). Degenerate triangles are left out.
class TriangleGrid {
 public:
  /// points: the triangles' corners; degenerate[t]: is_degenerate_triangle() of
/// triangle t (both outlive the grid). ticker (optional):
  /// 2 units a triangle. Parallel (TBB, the caller's arena).
  TriangleGrid(const Vec3* points, const std::vector<std::array<std::uint32_t, 3>>& triangles,
               const char* degenerate, WorkTicker* ticker = nullptr);
  ~TriangleGrid();
  TriangleGrid(const TriangleGrid&) = delete;
  TriangleGrid& operator=(const TriangleGrid&) = delete;

  /// The pair's PairRank (s, t live triangles with overlapping boxes).
  PairRank rank(std::uint32_t s, std::uint32_t t) const;
  /// Every pair of live triangles that share no corner and meet improperly, into
  /// out (parallel; the same pairs at any thread count). ticker: 1 unit a triangle.
  void find_disjoint_pairs(bool planar, RankedPairs& out, WorkTicker* ticker = nullptr) const;

 private:
  struct Impl;
  Impl* impl_;
};

/// The pairs of live triangles among `around` (the triangles with corner v, in any
/// order; a degenerate one may be listed twice) that share a corner, v the least of those they
/// share, and meet improperly, into out. Every pair that shares a corner is one
/// vertex's, so these calls over all vertices and find_disjoint_pairs() test each
/// pair of overlapping boxes once.
void find_adjacent_pairs(std::uint32_t v, const std::uint32_t* around, std::size_t n,
                         const Vec3* points, const std::vector<std::array<std::uint32_t, 3>>& triangles,
                         const char* degenerate, bool planar, const TriangleGrid& grid,
                         RankedPairs& out);

/// find_adjacent_pairs() at every vertex v < n_points, its triangles around[first[v]]
/// .. around[first[v + 1] - 1], in parallel blocks (the caller's arena), into out:
/// every pair that shares a corner, the same pairs at any thread count.
void find_all_adjacent_pairs(const std::uint32_t* first, const std::uint32_t* around, std::size_t n_points,
                             const Vec3* points, const std::vector<std::array<std::uint32_t, 3>>& triangles,
                             const char* degenerate, bool planar, const TriangleGrid& grid, RankedPairs& out);

/// Whether triangles s and t (point indices into points) meet anywhere but in
/// the vertices or edge they share: two triangles sharing an edge may only meet in
/// it, sharing a vertex only in it, sharing none not at all (closed triangles, so
/// touching counts). Exact (orient3d / orient2d). planar: every point has z == 0,
/// the test then runs in the plane. Precondition: neither triangle is degenerate
/// (is_degenerate_triangle() false).
bool triangles_meet_improperly(const Vec3* points, const std::array<std::uint32_t, 3>& s,
                               const std::array<std::uint32_t, 3>& t, bool planar);
inline bool triangles_meet_improperly(const std::vector<Vec3>& points, const std::array<std::uint32_t, 3>& s,
                                      const std::array<std::uint32_t, 3>& t, bool planar) {
  return triangles_meet_improperly(points.data(), s, t, planar);
}

/// Closed segments pq and uv (in a plane) share a point. Exact (orient2d).
bool segments_meet(const Vec2& p, const Vec2& q, const Vec2& u, const Vec2& v);

/// True when a, b, c are collinear (exactly): zero area in every axis projection.
bool is_degenerate_triangle(const Vec3& a, const Vec3& b, const Vec3& c);

/// Every pair of non-degenerate triangles that meet improperly
/// (triangles_meet_improperly()), through a TriangleGrid: boxes are compared
/// first, the exact test runs only on overlapping ones; pairs that share a corner
/// are tested around their least shared corner. Degenerate triangles are skipped
/// (validate() counts them separately). Expected O(T) time for meshes of roughly
/// even density; parallel (TBB, the caller's arena), the same result at any thread
/// count. Keeps the first max_examples pairs in PairRank order.
SelfIntersections find_self_intersections(const std::vector<Vec3>& points,
                                          const std::vector<std::array<std::uint32_t, 3>>& triangles,
                                          bool planar, std::size_t max_examples = 20);

}  // namespace sdmesh::detail
