#pragma once
/// The advancing front of Algorithms 1-3 (paper, sections 3 and 5), one for both
/// meshers: directed segments with the unmeshed region on their left, each in
/// the lists of its two points (so a -> b is found along a's short list and a
/// point's segments are at hand), slots reused, lazy stacks of keys for the next
/// segment to advance, the points' "ever on the front" marks (Sigma^i), and a
/// grid for "segments near a box" (conditions 12-13, and the surface mesher's
/// crossing test) de-duplicated by query stamps, which the latest segment enters
/// only once another is inserted (most are closed first). What differs between
/// the plane and the surface is a parameter: Extra, what a segment carries
/// besides its ends (nothing in the plane; the surface's normal and triangle
/// behind), and Grid (core/segment_grid.h: a dense 2D grid, hashed 3D cubes).
/// Not thread-safe; one per patch.
#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "core/edge_map.h"  // edge_key
#include "core/grid_cell.h"  // reuse_or_grow
#include "core/huge_pages.h"
#include "core/patch_problem.h"  // kNoTwin
#include "core/segment_grid.h"

namespace sdmesh::detail {

/// A mesher's share of a progress counter: report(n_met) adds the points its front
/// has met since the last report (relaxed: a progress figure, read by another
/// thread while this one meshes). Nothing without a counter.
class PlacedReporter {
 public:
  explicit PlacedReporter(std::atomic<std::size_t>* placed) : placed_(placed) {}
  void report(std::size_t met) {
    if (!placed_) return;
    placed_->fetch_add(met - reported_, std::memory_order_relaxed);
    reported_ = met;
  }

 private:
  std::atomic<std::size_t>* placed_;  // may be null
  std::size_t reported_ = 0;          // met at the last report
};

/// The twins a front hands over (mesh_plane(), run_front()): per half-edge 3 f + k
/// of its triangles, the half-edge the other way in the triangle across it, or
/// kNoTwin where the front did not pair it. A triangle that closes a front segment
/// pairs its half-edge there with the one the segment carries (the triangle
/// behind's); the segments it opens carry its own. Records nothing unless started.
class TwinRecorder {
 public:
  /// Records from now on, for up to about max_triangles triangles.
  void start(std::size_t max_triangles) {
    on_ = true;
    twins_.reserve(3 * max_triangles);
    advise_huge_pages(twins_.data(), twins_.capacity() * sizeof(twins_[0]));
  }
  /// The next triangle's three half-edges, unpaired.
  void add_triangle() {
    if (!on_) return;
    // Three push_backs, not an insert of a list (which copies through memmove).
    twins_.push_back(kNoTwin);
    twins_.push_back(kNoTwin);
    twins_.push_back(kNoTwin);
  }
  /// Pairs half-edge mine with other (nothing where other is kNoTwin).
  void pair(std::uint32_t mine, std::uint32_t other) {
    if (!on_ || other == kNoTwin) return;
    twins_[mine] = other;
    twins_[other] = mine;
  }
  /// Into out: the twins where valid and they cover the n_triangles triangles; else
  /// nothing (out empty).
  void hand_over(std::vector<std::uint32_t>& out, bool valid, std::size_t n_triangles) {
    out.clear();
    if (valid && twins_.size() == 3 * n_triangles) out.swap(twins_);
  }

 private:
  bool on_ = false;
  std::vector<std::uint32_t> twins_;
};

/// A directed front segment a -> b.
struct Segment {
  std::uint32_t a = 0, b = 0;
};

template <class Extra, class Grid, int kStacks = 1>
class AdvancingFront {
 public:
  static constexpr std::uint32_t kNone = ~std::uint32_t{0};
  /// A slot: the segment a -> b, its Extra, and the next segment at a and at b.
  struct Slot : Extra {
    std::uint32_t a = 0, b = 0;
    std::uint32_t next_a = kNone, next_b = kNone;
  };

  AdvancingFront() = default;
  /// n_points: the patch's points; n_hint: the expected front size.
  AdvancingFront(std::size_t n_points, Grid grid, std::size_t n_hint) { reset(n_points, std::move(grid), n_hint); }
  void reset(std::size_t n_points, Grid grid, std::size_t n_hint) {
    grid_ = std::move(grid);
    assign_huge(first_, n_points, kNone);
    ever_.assign(n_points, 0);
    n_met_ = 0;
    n_replaced_ = 0;
    slots_.clear();
    slots_.reserve(n_hint);
    stamp_.clear();
    stamp_.reserve(n_hint);
    free_.clear();
    size_ = 0;
    pending_ = kNone;
  }

  /// Adds a -> b with its extra, its key on stack `stack`; returns its slot. An
  /// a -> b already there (only where a mesher's preconditions fail) leaves the
  /// points' lists but stays in the grid, its slot never reused.
  std::uint32_t insert(std::uint32_t a, std::uint32_t b, const Extra& extra, int stack = 0) {
    if (const std::uint32_t old = find(a, b); old != kNone) {
      unlink(old, a);
      unlink(old, b);
      --size_;
      ++n_replaced_;
    }
    const std::uint32_t slot = reuse_or_grow(free_, [&] {
      slots_.emplace_back();
      stamp_.push_back(0);
      return static_cast<std::uint32_t>(slots_.size() - 1);
    });
    Slot& s = slots_[slot];
    static_cast<Extra&>(s) = extra;
    s.a = a, s.b = b, s.next_a = first_[a], s.next_b = first_[b];
    first_[a] = first_[b] = slot;
    n_met_ += 2u - ever_[a] - ever_[b];
    ever_[a] = ever_[b] = 1;
    ++size_;
    stacks_[stack].push_back(edge_key(a, b));
    // Into the grid only once another segment is inserted: the one a step opens
    // last is usually the next one taken and closed, so it never enters the grid
    // (for_each_near() visits the pending one too).
    if (pending_ != kNone) grid_.add(pending_, slots_[pending_].a, slots_[pending_].b);
    pending_ = slot;
    return slot;
  }
  /// Removes a -> b if present; returns whether it was. extra (may be null) gets
  /// what the segment carried.
  bool erase(std::uint32_t a, std::uint32_t b, Extra* extra = nullptr) {
    const std::uint32_t slot = find(a, b);
    if (slot == kNone) return false;
    if (extra) *extra = static_cast<const Extra&>(slots_[slot]);
    if (slot == pending_) pending_ = kNone;
    else grid_.remove(slot, a, b);
    unlink(slot, a);
    unlink(slot, b);
    --size_;
    free_.push_back(slot);
    return true;
  }
  /// The slot of a -> b, or kNone: a walk along a's list (the segments at a point
  /// of the front, usually two; memory near the front).
  std::uint32_t find(std::uint32_t a, std::uint32_t b) const {
    for (std::uint32_t slot = first_[a]; slot != kNone;) {
      const Slot& s = slots_[slot];
      if (s.a == a) {
        if (s.b == b) return slot;
        slot = s.next_a;
      } else {
        slot = s.next_b;
      }
    }
    return kNone;
  }
  std::uint32_t find(std::uint64_t key) const {
    return find(static_cast<std::uint32_t>(key >> 32), static_cast<std::uint32_t>(key));
  }
  bool contains(std::uint32_t a, std::uint32_t b) const { return find(a, b) != kNone; }

  /// The next key still on the front: stack 0's last, else stack 1's, ... False
  /// when every stack is empty.
  bool pop(std::uint64_t& key) {
    for (auto& stack : stacks_) {
      while (!stack.empty()) {
        key = stack.back();
        stack.pop_back();
        if (find(key) != kNone) return true;
      }
    }
    return false;
  }
  /// Stack i, to push keys back (deferred segments).
  std::vector<std::uint64_t>& stack(int i) { return stacks_[i]; }

  Slot& operator[](std::uint32_t slot) { return slots_[slot]; }
  const Slot& operator[](std::uint32_t slot) const { return slots_[slot]; }
  /// Slots ever used (live or free); a live slot s has find(s.a, s.b) == s.
  std::size_t n_slots() const { return slots_.size(); }
  /// Segments on the front.
  std::size_t size() const { return size_; }
  /// Inserts that found their segment already there (a mesher's preconditions failed).
  std::size_t n_replaced() const { return n_replaced_; }

  /// Whether v was ever an end of a front segment.
  bool ever(std::uint32_t v) const { return ever_[v] != 0; }
  /// Marks v as met by the front (a triangle's new corner whose edges closed).
  void mark(std::uint32_t v) {
    n_met_ += 1u - ever_[v];
    ever_[v] = 1;
  }
  /// Points ever met by the front (ever() or marked): the points it has placed.
  std::size_t n_met() const { return n_met_; }
  /// Whether v may still be a candidate (Sigma^i): never on the front, or on it now.
  bool available(std::uint32_t v) const { return !ever_[v] || first_[v] != kNone; }
  /// Segments at v.
  std::uint32_t n_incident(std::uint32_t v) const {
    std::uint32_t n = 0;
    for_each_at(v, [&](std::uint32_t) { ++n; });
    return n;
  }
  /// Calls f(slot) for every segment at v, the latest first.
  template <class F>
  void for_each_at(std::uint32_t v, F&& f) const {
    for (std::uint32_t slot = first_[v]; slot != kNone;) {
      const std::uint32_t next = slots_[slot].a == v ? slots_[slot].next_a : slots_[slot].next_b;
      f(slot);
      slot = next;
    }
  }
  void prefetch(std::uint32_t v) const { __builtin_prefetch(&first_[v], 1); }

  /// Calls f(slot) once for every front segment registered in a grid cell that
  /// meets the box [lo, hi] and for the one not registered yet (a superset of
  /// those meeting the box), or, where the grid declines the box, for every
  /// segment; stops when f returns true.
  template <class F>
  [[gnu::always_inline]] void for_each_near(const typename Grid::Point& lo, const typename Grid::Point& hi, F&& f) {
    if (++query_stamp_ == 0) {
      std::fill(stamp_.begin(), stamp_.end(), 0);
      query_stamp_ = 1;
    }
    auto once = [&](std::uint32_t slot) {
      if (stamp_[slot] == query_stamp_) return false;
      stamp_[slot] = query_stamp_;
      return static_cast<bool>(f(slot));
    };
    if (pending_ != kNone && once(pending_)) return;
    if (grid_.for_each_candidate(lo, hi, slots_.size(), once)) return;
    for (std::uint32_t slot = 0; slot < slots_.size(); ++slot)
      if (find(slots_[slot].a, slots_[slot].b) == slot && once(slot)) return;
  }

  /// Every segment on the front, in slot order. O(slots).
  std::vector<Segment> segments() const {
    std::vector<Segment> out;
    for (std::uint32_t slot = 0; slot < slots_.size(); ++slot) {
      const Slot& s = slots_[slot];
      if (find(s.a, s.b) == slot) out.push_back({s.a, s.b});
    }
    return out;
  }

 private:
  // Takes slot out of v's list.
  void unlink(std::uint32_t slot, std::uint32_t v) {
    std::uint32_t* at = &first_[v];
    while (*at != slot) at = slots_[*at].a == v ? &slots_[*at].next_a : &slots_[*at].next_b;
    *at = slots_[slot].a == v ? slots_[slot].next_a : slots_[slot].next_b;
  }

  Grid grid_;
  std::uint32_t pending_ = kNone;  // the latest insert, not in the grid yet (kNone: none)
  std::vector<std::uint32_t> first_;  // per point: the latest segment at it
  std::vector<std::uint8_t> ever_;    // per point: ever an end of a segment
  std::size_t n_met_ = 0;             // points with ever_ set
  std::vector<Slot> slots_;
  std::vector<std::uint32_t> free_;
  std::vector<std::uint32_t> stamp_;  // per slot, for de-duplicating grid queries
  std::uint32_t query_stamp_ = 0;
  std::size_t size_ = 0;
  std::size_t n_replaced_ = 0;
  std::array<std::vector<std::uint64_t>, kStacks> stacks_;
};

/// What a plane segment carries: the half-edge b -> a of the triangle behind it
/// (3 f + k: corner k of triangle f to corner k + 1), kNone on a loop or a
/// constraint; the mesher hands these over as the triangles' twins.
struct PlaneExtra {
  std::uint32_t behind = kNoTwin;
};

/// The front of Algorithms 1-2 over a fixed point array: S_D and S_ND (the
/// Delaunay and non-Delaunay parts) as two stacks, S_ND advanced first.
class Front {
 public:
  /// points: the patch's points (kept by reference); n_hint: expected front size.
  Front(const std::vector<Vec2>& points, std::size_t n_hint)
      : front_(points.size(), SegmentGrid2(points), n_hint) {}

  /// Adds a -> b; delaunay selects the part (S_D when true, S_ND otherwise);
  /// behind: the half-edge b -> a of the triangle behind it (kNoTwin: none).
  void insert(std::uint32_t a, std::uint32_t b, bool delaunay, std::uint32_t behind = kNoTwin) {
    front_.insert(a, b, PlaneExtra{behind}, delaunay ? 1 : 0);
  }
  /// Removes a -> b if present; returns whether it was, and then (behind not null)
  /// the half-edge it was inserted with.
  bool erase(std::uint32_t a, std::uint32_t b, std::uint32_t* behind = nullptr) {
    PlaneExtra extra;
    if (!front_.erase(a, b, &extra)) return false;
    if (behind) *behind = extra.behind;
    return true;
  }
  /// Inserts that found their segment already on the front (never, where the
  /// mesher's preconditions hold): the half-edges behind are then incomplete.
  std::size_t n_replaced() const { return front_.n_replaced(); }
  /// Whether a -> b is on the front.
  bool contains(std::uint32_t a, std::uint32_t b) const { return front_.contains(a, b); }
  /// Algorithm 2 (a): the last segment of S_ND, else the last of S_D.
  /// Returns false when the front is empty.
  bool next(Segment& s) {
    std::uint64_t key;
    if (!front_.pop(key)) return false;
    s = {static_cast<std::uint32_t>(key >> 32), static_cast<std::uint32_t>(key)};
    return true;
  }
  /// Number of front segments.
  std::size_t size() const { return front_.size(); }
  /// Every segment on the front (for error reports). O(segments ever stored).
  std::vector<Segment> segments() const { return front_.segments(); }
  /// Number of front segments incident to point v (0 for unused or finished points).
  std::uint32_t n_incident(std::uint32_t v) const { return front_.n_incident(v); }
  /// Whether v may still be a candidate (Sigma^i): never on the front, or on it now.
  bool available(std::uint32_t v) const { return front_.available(v); }
  /// Points ever on the front: the points it has placed.
  std::size_t n_met() const { return front_.n_met(); }
  /// Calls f(Segment) once for every front segment registered in a grid cell that
  /// meets the box [lo, hi] (a superset of the segments meeting the box).
  template <class F>
  void for_each_near(const Vec2& lo, const Vec2& hi, F&& f) {
    front_.for_each_near(lo, hi, [&](std::uint32_t slot) {
      f(Segment{front_[slot].a, front_[slot].b});
      return false;
    });
  }

 private:
  AdvancingFront<PlaneExtra, SegmentGrid2, 2> front_;
};

}  // namespace sdmesh::detail
