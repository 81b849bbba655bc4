#pragma once
/// The advancing front of Algorithms 1-2 (paper, section 3): directed segments
/// with the unmeshed region on their left, split into the Delaunay part S_D and
/// the non-Delaunay part S_ND, with a uniform grid for "front segments near a
/// triangle" queries (conditions 12-13) so that no query scans the whole front.
#include <cstdint>
#include <vector>

#include "core/edge_map.h"  // edge_key
#include "core/grid_cell.h"
#include "core/predicates.h"

namespace sdmesh::detail {

/// A directed front segment a -> b.
struct Segment {
  std::uint32_t a = 0, b = 0;
};

/// The front over a fixed point array. Not thread-safe; one per patch.
class Front {
 public:
  /// points: the patch's points (kept by reference); n_hint: expected front size.
  Front(const std::vector<Vec2>& points, std::size_t n_hint);

  /// Adds a -> b; delaunay selects the part (S_D when true, S_ND otherwise).
  void insert(std::uint32_t a, std::uint32_t b, bool delaunay);
  /// Removes a -> b if present; returns whether it was.
  bool erase(std::uint32_t a, std::uint32_t b);
  /// Whether a -> b is on the front.
  bool contains(std::uint32_t a, std::uint32_t b) const { return find(a, b) != kNone; }
  /// Algorithm 2 (a): the last segment of S_ND, else the last of S_D.
  /// Returns false when the front is empty.
  bool next(Segment& s);
  /// Number of front segments.
  std::size_t size() const { return size_; }
  /// Every segment on the front (for error reports). O(segments ever stored).
  std::vector<Segment> segments() const {
    std::vector<Segment> out;
    for (std::uint32_t slot = 0; slot < segments_.size(); ++slot) {
      const Segment& s = segments_[slot];
      if (find(s.a, s.b) == slot) out.push_back(s);
    }
    return out;
  }
  /// Number of front segments incident to point v (0 for unused or finished points).
  std::uint32_t n_incident(std::uint32_t v) const { return state_[v].incident > 0 ? state_[v].incident - 1 : 0; }
  /// Whether v may still be a candidate (Sigma^i): never on the front, or on it now.
  bool available(std::uint32_t v) const { return state_[v].incident != 1; }

  /// Calls f(Segment) once for every front segment registered in a grid cell that
  /// meets the box [lo, hi] (a superset of the segments meeting the box).
  template <class F>
  void for_each_near(const Vec2& lo, const Vec2& hi, F&& f);

 private:
  // Grid column / row of a coordinate, clamped to the grid.
  int column(double x) const { return clamped_cell((x - origin_.x) * inv_cell_, nx_); }
  int row(double y) const { return clamped_cell((y - origin_.y) * inv_cell_, ny_); }
  void cell_range(double x0, double y0, double x1, double y1, int& cx0, int& cy0, int& cx1,
                  int& cy1) const {
    cx0 = column(x0), cx1 = column(x1), cy0 = row(y0), cy1 = row(y1);
  }
  // Visits every cell a segment is registered in (the same set on insert and erase).
  template <class F>
  void for_each_cell(const Segment& s, F&& f) const;

  static constexpr std::uint32_t kNone = ~std::uint32_t{0};
  // The slot of a -> b, or kNone: a's chain of outgoing segments (one or two long
  // but where the front touches itself), no hashing, and the memory is a's own.
  std::uint32_t find(std::uint32_t a, std::uint32_t b) const {
    std::uint32_t slot = state_[a].out;
    while (slot != kNone && segments_[slot].b != b) slot = next_out_[slot];
    return slot;
  }

  // Per point: the first front segment leaving it, and 0 when it never was on the
  // front, else 1 + its number of front segments.
  struct PointState {
    std::uint32_t out = kNone, incident = 0;
  };
  const std::vector<Vec2>& points_;
  std::vector<PointState> state_;
  std::vector<Segment> segments_;      // slots; free ones listed in free_
  std::vector<std::uint32_t> next_out_;  // per slot: the next segment leaving its start
  std::vector<std::uint32_t> free_;
  std::vector<std::uint32_t> stamp_;   // per slot, for de-duplicating grid queries
  std::uint32_t query_stamp_ = 0;
  std::size_t size_ = 0;
  std::vector<std::uint64_t> stack_nd_, stack_d_;  // lazy stacks of keys
  // The grid: cells of size cell_ over [origin_, origin_ + n_ * cell_]. A cell's
  // segments are a singly linked list of nodes (head_: first node or kNoNode),
  // the nodes of erased segments reused (free_node_): no allocation per cell, and
  // the few nodes in use stay in cache.
  struct Node {
    std::uint32_t slot, next;
  };
  static constexpr std::uint32_t kNoNode = ~std::uint32_t{0};
  Vec2 origin_;
  double inv_cell_ = 1;
  int nx_ = 1, ny_ = 1;
  std::vector<std::uint32_t> head_;
  std::vector<Node> nodes_;
  std::uint32_t free_node_ = kNoNode;
};

template <class F>
void Front::for_each_near(const Vec2& lo, const Vec2& hi, F&& f) {
  int cx0, cy0, cx1, cy1;
  cell_range(lo.x, lo.y, hi.x, hi.y, cx0, cy0, cx1, cy1);
  if (++query_stamp_ == 0) {
    std::fill(stamp_.begin(), stamp_.end(), 0);
    query_stamp_ = 1;
  }
  for (int cy = cy0; cy <= cy1; ++cy) {
    for (int cx = cx0; cx <= cx1; ++cx) {
      for (std::uint32_t k = head_[static_cast<std::size_t>(cy) * nx_ + cx]; k != kNoNode; k = nodes_[k].next) {
        const std::uint32_t slot = nodes_[k].slot;
        if (stamp_[slot] == query_stamp_) continue;
        stamp_[slot] = query_stamp_;
        f(segments_[slot]);
      }
    }
  }
}

}  // namespace sdmesh::detail
