#pragma once
/// The edges that have left the surface front (they have all the triangles they will
/// get), per point: a short inline list of the other ends, and beside the lists a
/// hash set for the edges of points with more (a point with many edges). Inline, as
/// the front's acceptance test asks it on every candidate.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "core/edge_map.h"
#include "core/huge_pages.h"

namespace sdmesh::detail {

class ClosedEdges {
 public:
  static constexpr std::uint32_t kInline = 10;  // closed edges kept per point before overflowing

  explicit ClosedEdges(std::size_t n_points)
      // Written before read (count_ says how many): no need to clear it.
      : nbr_(new std::uint32_t[kInline * n_points]) {
    advise_huge_pages(nbr_.get(), kInline * n_points * sizeof(std::uint32_t));
    assign_huge(count_, n_points, std::uint32_t{0});
  }

  /// Whether edge ab (either way) has been closed.
  bool contains(std::uint32_t a, std::uint32_t b) const {
    const std::uint32_t* list = &nbr_[std::size_t{a} * kInline];
    for (std::uint32_t i = 0, n = std::min<std::uint32_t>(count_[a], kInline); i < n; ++i)
      if (list[i] == b) return true;
    if (count_[a] <= kInline && count_[b] <= kInline) return false;
    return overflow_.find(edge_key(std::min(a, b), std::max(a, b))) != EdgeMap::kNone;
  }

  /// Records that edge ab left the front: in each end's list, or beside them when a
  /// list is full.
  void insert(std::uint32_t a, std::uint32_t b) {
    bool overflow = false;
    for (auto [u, v] : {std::pair{a, b}, std::pair{b, a}}) {
      if (count_[u] < kInline) nbr_[std::size_t{u} * kInline + count_[u]] = v;
      else overflow = true;
      ++count_[u];
    }
    if (overflow) overflow_.insert(edge_key(std::min(a, b), std::max(a, b)), 1);
  }

  /// Starts fetching point p's list, which the next insert will write.
  void prefetch(std::uint32_t p) const {
    __builtin_prefetch(&count_[p], 1);
    __builtin_prefetch(&nbr_[std::size_t{p} * kInline], 1);
  }

 private:
  std::unique_ptr<std::uint32_t[]> nbr_;  // per point, kInline ends of its closed edges
  std::vector<std::uint32_t> count_;
  EdgeMap overflow_;                      // closed edges at points with full lists
};

}  // namespace sdmesh::detail
