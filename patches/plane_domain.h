#pragma once
/// Turns one plane patch of a model into the mesher's PlaneProblem, checking the
/// geometric preconditions of Theorem 4 with exact predicates.
#include <algorithm>
#include <array>
#include <cstdint>
#include <vector>

#include <sdmesh/model.h>

#include "core/plane_mesher.h"
#include "patches/prepared_model.h"

namespace sdmesh::detail {

/// A patch in the mesher's local indexing.
struct PlanePatch {
  PlaneProblem problem;
  std::vector<std::uint32_t> global;  ///< local index -> model point index
  double area = 0;                    ///< area enclosed by the loops, as meshed (> 0)
  /// The patch's loops all run clockwise (its normal is -z): the problem holds them
  /// reversed, and the mesher's counter-clockwise triangles must be reversed back.
  bool reversed = false;
};

/// Builds patch p (z ignored). Throws InputError, naming the file and line, when
/// two points coincide, a point repeats on the loops, loop segments cross or touch,
/// a loop has no area, a hole is not inside its outer loop (or an outer loop is
/// inside another), or an interior point is outside the domain or on its boundary.
/// O(n log n) in the patch's n points for well-spread inputs.
PlanePatch make_plane_patch(const PreparedModel& prepared, std::size_t p);

/// Exact winding-number queries against a set of segments, bucketed in
/// horizontal bands so that a query looks at the segments near its y only.
class WindingIndex {
 public:
  /// segments: pairs of indices into points, each directed.
  WindingIndex(const std::vector<Vec2>& points,
               const std::vector<std::array<std::uint32_t, 2>>& segments);
  /// Winding number of q about the segments, skipping those with skip(segment index)
  /// true; on_boundary is set when q lies on a (non-skipped) segment.
  template <class Skip>
  int winding(const Vec2& q, bool& on_boundary, Skip&& skip) const;

 private:
  const std::vector<Vec2>& points_;
  const std::vector<std::array<std::uint32_t, 2>>& segments_;
  double y0_ = 0, inv_band_ = 1;
  int n_bands_ = 1;
  std::vector<std::uint32_t> band_start_, band_items_;
  int band_of(double y) const;
};

template <class Skip>
int WindingIndex::winding(const Vec2& q, bool& on_boundary, Skip&& skip) const {
  on_boundary = false;
  int w = 0;
  const int b = band_of(q.y);
  for (std::uint32_t k = band_start_[b]; k < band_start_[b + 1]; ++k) {
    const std::uint32_t si = band_items_[k];
    if (skip(si)) continue;
    const Vec2& u = points_[segments_[si][0]];
    const Vec2& v = points_[segments_[si][1]];
    if (std::min(u.y, v.y) <= q.y && q.y <= std::max(u.y, v.y) &&
        std::min(u.x, v.x) <= q.x && q.x <= std::max(u.x, v.x) && orient2d_inline(u, v, q) == 0) {
      on_boundary = true;
    }
    // Half-open crossing rule on the horizontal ray to the right of q.
    if ((u.y > q.y) != (v.y > q.y)) {
      const int o = orient2d_inline(u, v, q);
      if (v.y > u.y && o > 0) ++w;
      if (v.y < u.y && o < 0) --w;
    }
  }
  return w;
}

}  // namespace sdmesh::detail
