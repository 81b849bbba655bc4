#pragma once
/// A uniform grid of cubes over a patch's points, for the surface mesher's small
/// ball queries (Algorithm 3, step 3): the points of one cube are stored together,
/// so a query reads a few short runs of memory instead of walking the k-d tree.
#include <algorithm>
#include <cstdint>
#include <vector>

#include "core/edge_map.h"
#include "core/huge_pages.h"
#include "core/vec3.h"

namespace sdmesh::detail {

/// Cubes of side `cell` from `origin`; cube coordinates clamp to [0, 2e6].
/// Thread safety: concurrent queries on one grid are safe.
class PointGrid3 {
 public:
  /// Balls that span more cubes than this, or whose cubes hold more points, are
  /// left to the caller (the k-d tree does them better).
  static constexpr std::uint32_t kMaxCells = 64;
  static constexpr std::uint32_t kMaxPoints = 512;

  /// Orders the points by cube, the cubes in the order in which `order` (every
  /// index once, e.g. the k-d tree's leaf order) first meets them, the points of a
  /// cube in that order; returns new -> old. Call attach() with the points
  /// permuted that way before any query. O(n).
  std::vector<std::uint32_t> build(const std::vector<Vec3>& points, const std::vector<std::uint32_t>& order,
                                   const Vec3& origin, double cell) {
    origin_ = origin;
    cell_ = cell;
    ids_ = EdgeMap(points.size() / 4 + 16);
    start_.clear();
    std::vector<std::uint32_t> cube;
    assign_huge(cube, points.size(), std::uint32_t{0});
    for (std::uint32_t i : order) {
      const std::uint64_t key = key_of(points[i]);
      std::uint32_t id = ids_.find(key);
      if (id == EdgeMap::kNone) {
        id = static_cast<std::uint32_t>(start_.size());
        ids_.insert(key, id);
        start_.push_back(0);
      }
      cube[i] = id;
      ++start_[id];
    }
    // Counts -> first index of each cube (start_[id] .. start_[id + 1]).
    std::uint32_t sum = 0;
    for (auto& s : start_) {
      const std::uint32_t c = s;
      s = sum;
      sum += c;
    }
    start_.push_back(sum);
    std::vector<std::uint32_t> next(start_.begin(), start_.end() - 1);
    std::vector<std::uint32_t> new_to_old;
    assign_huge(new_to_old, points.size(), std::uint32_t{0});
    for (std::uint32_t i : order) new_to_old[next[cube[i]]++] = i;
    return new_to_old;
  }

  /// The points in the order build() returned (kept by reference).
  void attach(const std::vector<Vec3>& points) { points_ = &points; }

  /// Appends to out the indices of the points q with
  /// (c.x-q.x)^2 + (c.y-q.y)^2 + (c.z-q.z)^2 < radius^2, summed in that order: the
  /// very test of the k-d tree's radius query, so both give the same set. Returns
  /// false, out untouched, when the ball is too big for the grid (kMaxCells,
  /// kMaxPoints). O(cubes + points in them).
  bool radius_query(const Vec3& c, double radius, std::vector<std::uint32_t>& out) const {
    // The box of the ball, widened far beyond rounding so that no point of the ball
    // falls outside its cubes.
    const double m = radius * 1e-9 + 1e-9 * (std::abs(c.x) + std::abs(c.y) + std::abs(c.z)) + 1e-300;
    const double w = radius + m;
    const std::uint64_t x0 = coord(c.x - w, origin_.x), x1 = coord(c.x + w, origin_.x);
    const std::uint64_t y0 = coord(c.y - w, origin_.y), y1 = coord(c.y + w, origin_.y);
    const std::uint64_t z0 = coord(c.z - w, origin_.z), z1 = coord(c.z + w, origin_.z);
    if (!(w < 1e300) || (x1 - x0 + 1) * (y1 - y0 + 1) * (z1 - z0 + 1) > kMaxCells) return false;
    std::uint32_t first[kMaxCells], last[kMaxCells];
    std::uint32_t n_runs = 0, n_points = 0;
    for (std::uint64_t x = x0; x <= x1; ++x)
      for (std::uint64_t y = y0; y <= y1; ++y)
        for (std::uint64_t z = z0; z <= z1; ++z) {
          const std::uint32_t id = ids_.find((x << 42) | (y << 21) | z);
          if (id == EdgeMap::kNone) continue;
          first[n_runs] = start_[id];
          last[n_runs] = start_[id + 1];
          n_points += last[n_runs] - first[n_runs];
          ++n_runs;
        }
    if (n_points > kMaxPoints) return false;
    const double r2 = radius * radius;
    const Vec3* p = points_->data();
    for (std::uint32_t k = 0; k < n_runs; ++k)
      for (std::uint32_t i = first[k]; i < last[k]; ++i) {
        const double dx = c.x - p[i].x, dy = c.y - p[i].y, dz = c.z - p[i].z;
        double d2 = dx * dx;
        d2 += dy * dy;
        d2 += dz * dz;
        if (d2 < r2) out.push_back(i);
      }
    return true;
  }

 private:
  std::uint64_t coord(double v, double o) const {
    const double t = (v - o) / cell_;
    return t < 0 ? 0 : (t < 2e6 ? static_cast<std::uint64_t>(static_cast<std::int64_t>(t)) : std::uint64_t{2000000});
  }
  std::uint64_t key_of(const Vec3& p) const {
    return (coord(p.x, origin_.x) << 42) | (coord(p.y, origin_.y) << 21) | coord(p.z, origin_.z);
  }

  Vec3 origin_;
  double cell_ = 1;
  EdgeMap ids_;                       // packed cube coordinates -> cube number
  std::vector<std::uint32_t> start_;  // cube number -> its first point; one past the end last
  const std::vector<Vec3>* points_ = nullptr;
};

}  // namespace sdmesh::detail
