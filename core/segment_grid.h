#pragma once
/// The grids that answer "front segments near a box" for the advancing front
/// (core/front.h): what differs between the plane and the surface front. Each
/// registers a segment (by slot) in the cells its box meets, the same cells on
/// add and remove, and visits the slots registered in the cells a query box
/// meets (a superset of the segments meeting the box; a slot may come twice).
#include <algorithm>
#include <cstdint>
#include <vector>

#include "core/edge_map.h"
#include "core/grid_cell.h"
#include "core/predicates.h"
#include "core/vec3.h"

namespace sdmesh::detail {

/// The plane front's grid: a dense grid over the patch's box, about one cell per
/// two points; a cell's slots are a singly linked list of nodes, the nodes of
/// removed segments reused (no allocation per cell; the few nodes in use stay in
/// cache).
class SegmentGrid2 {
 public:
  using Point = Vec2;
  SegmentGrid2() = default;
  /// points: the patch's points (kept by pointer).
  explicit SegmentGrid2(const std::vector<Vec2>& points);

  void add(std::uint32_t slot, std::uint32_t a, std::uint32_t b);
  void remove(std::uint32_t slot, std::uint32_t a, std::uint32_t b);
  /// Calls f(slot) for the slots in the cells that meet [lo, hi] until f returns
  /// true. Always answers (returns true): the grid is bounded.
  template <class F>
  bool for_each_candidate(const Vec2& lo, const Vec2& hi, std::size_t n_slots, F&& f) const;

 private:
  int column(double x) const { return clamped_cell((x - origin_.x) * inv_cell_, nx_); }
  int row(double y) const { return clamped_cell((y - origin_.y) * inv_cell_, ny_); }
  template <class F>
  void for_each_cell(std::uint32_t a, std::uint32_t b, F&& f) const;

  struct Node {
    std::uint32_t slot, next;
  };
  static constexpr std::uint32_t kNoNode = ~std::uint32_t{0};
  const std::vector<Vec2>* points_ = nullptr;
  Vec2 origin_;
  double inv_cell_ = 1;
  int nx_ = 1, ny_ = 1;
  std::vector<std::uint32_t> head_;  // per cell: first node or kNoNode
  std::vector<std::uint32_t> point_cell_;  // per point: its column | row << 16
  std::vector<Node> nodes_;
  std::uint32_t free_node_ = kNoNode;
};

template <class F>
[[gnu::always_inline]] inline bool SegmentGrid2::for_each_candidate(const Vec2& lo, const Vec2& hi, std::size_t, F&& f) const {
  const int cx0 = column(lo.x), cx1 = column(hi.x), cy0 = row(lo.y), cy1 = row(hi.y);
  for (int cy = cy0; cy <= cy1; ++cy)
    for (int cx = cx0; cx <= cx1; ++cx)
      for (std::uint32_t k = head_[static_cast<std::size_t>(cy) * nx_ + cx]; k != kNoNode; k = nodes_[k].next)
        if (f(nodes_[k].slot)) return true;
  return true;
}

/// The surface front's grid: cubes of a given side from an origin, hashed (only
/// the cubes near the front exist; a cube the front has left goes back to a pool
/// with its capacity, so the map stays small and in cache).
class SegmentGrid3 {
 public:
  using Point = Vec3;
  SegmentGrid3() = default;
  /// points: the patch's points (kept by pointer); cubes of side cell from origin.
  SegmentGrid3(const std::vector<Vec3>& points, const Vec3& origin, double cell)
      : points_(&points), origin_(origin), cell_(cell), inv_cell_(1 / cell) {}

  /// A segment whose box meets more than kMaxCubes cubes is kept in a list of its
  /// own that every query visits: a far point joined to the patch (a fuzz input
  /// put one 5e6 loop segments away) would otherwise enter millions of cubes.
  static constexpr double kMaxCubes = 64;
  void add(std::uint32_t slot, std::uint32_t a, std::uint32_t b);
  void remove(std::uint32_t slot, std::uint32_t a, std::uint32_t b);
  /// Calls f(slot) for the long segments (below) and the slots in the cubes that
  /// meet [lo, hi] until f returns true; declines (returns false, calling nothing)
  /// when the box is over 16 cubes wide and meets more cubes than 4 n_slots + 64
  /// (a big ball late in a stalled patch): the caller then tests every segment.
  template <class F>
  bool for_each_candidate(const Vec3& lo, const Vec3& hi, std::size_t n_slots, F&& f) const;

 private:
  std::uint64_t index(double v, double o) const { return cube_coord((v - o) * inv_cell_); }
  // The cubes a box lo..hi meets (lo and hi in any order on each axis).
  CubeRange cubes(const Vec3& lo, const Vec3& hi) const {
    return {index(std::min(lo.x, hi.x), origin_.x), index(std::max(lo.x, hi.x), origin_.x),
            index(std::min(lo.y, hi.y), origin_.y), index(std::max(lo.y, hi.y), origin_.y),
            index(std::min(lo.z, hi.z), origin_.z), index(std::max(lo.z, hi.z), origin_.z)};
  }

  // A cube's slots: a chain of blocks of one cache line each, the first named by
  // cell_ids_ (most cubes hold a handful of segments: one block, read at once).
  static constexpr std::uint32_t kNoBlock = ~std::uint32_t{0};
  static constexpr std::uint32_t kBlockSlots = 14;
  struct alignas(64) Block {
    std::uint32_t n = 0;               // slots in use in this block
    std::uint32_t next = kNoBlock;     // the chain's next block, or kNoBlock
    std::uint32_t slot[kBlockSlots];
  };
  std::uint32_t new_block();
  void leave(std::uint32_t head, std::uint32_t slot);

  const std::vector<Vec3>* points_ = nullptr;
  Vec3 origin_;
  double cell_ = 1, inv_cell_ = 1;
  EdgeMap cell_ids_;                       // cube key -> its first block
  std::vector<Block> blocks_;
  std::vector<std::uint32_t> free_blocks_;  // blocks_ not in a chain
  std::vector<std::uint64_t> block_key_;    // per first block of a chain, its cube's key
  // Per slot, the first blocks of the cubes it is registered in (when at most kMax).
  struct SegmentCells {
    static constexpr std::uint32_t kMax = 4;
    static constexpr std::uint32_t kLong = ~std::uint32_t{0};  // n of a segment in long_
    std::uint32_t n = 0;
    std::uint32_t id[kMax];
  };
  std::vector<SegmentCells> seg_cells_;
  std::vector<std::uint32_t> long_;  // the slots of segments over more than kMaxCubes cubes
};

template <class F>
[[gnu::always_inline]] inline bool SegmentGrid3::for_each_candidate(const Vec3& lo, const Vec3& hi, std::size_t n_slots, F&& f) const {
  const double extent = std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z});
  const CubeRange box = cubes(lo, hi);
  if (extent > 16 * cell_ && box.count() > 4 * static_cast<double>(n_slots) + 64) return false;
  for (std::uint32_t slot : long_)
    if (f(slot)) return true;
  bool stop = false;
  box.for_each([&](std::uint64_t cube) {
    if (stop) return;
    for (std::uint32_t b = cell_ids_.find(cube); b != kNoBlock; b = blocks_[b].next) {
      const Block& block = blocks_[b];
      for (std::uint32_t i = 0; i < block.n; ++i)
        if (f(block.slot[i])) {
          stop = true;
          return;
        }
    }
  });
  return true;
}

}  // namespace sdmesh::detail
