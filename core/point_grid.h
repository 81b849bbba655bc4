#pragma once
/// A uniform grid of cubes over a patch's points, for the surface mesher's small
/// ball queries (Algorithm 3, step 3): the points of one cube are stored together,
/// so a query reads a few short runs of memory instead of walking the k-d tree.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

#include "core/edge_map.h"
#include "core/grid_cell.h"
#include "core/huge_pages.h"
#include "core/vec3.h"
#include "core/tolerances.h"

namespace sdmesh::detail {

/// Cubes of side `cell` from `origin`; cube coordinates clamp to [0, 2e6].
/// Thread safety: concurrent radius queries on one grid are safe; nearest() is not.
class PointGrid3 {
 public:
  /// Balls that span more cubes than this, or whose cubes hold more points, are
  /// left to the caller (the k-d tree does them better).
  static constexpr std::uint32_t kMaxCells = 64;
  static constexpr std::uint32_t kMaxPoints = 512;
  /// nearest() gives up after looking up this many cubes.
  static constexpr std::size_t kMaxRingCubes = 4096;
  /// nearest() on at most this many points looks at all of them.
  static constexpr std::size_t kAllPoints = 256;

  /// Orders the points by cube, the cubes along a Morton curve, the points of a
  /// cube in their given order; returns new -> old. Call attach() with the points
  /// permuted that way before any query. O(n + cubes log cubes).
  std::vector<std::uint32_t> build(const std::vector<Vec3>& points, const Vec3& origin, double cell) {
    origin_ = origin;
    cell_ = cell;
    inv_cell_ = 1 / cell;
    clamped_ = false;
    EdgeMap first_seen(points.size() / 4 + 16);
    std::vector<std::uint64_t> keys;
    std::vector<std::uint32_t> cube;
    assign_huge(cube, points.size(), std::uint32_t{0});
    for (std::uint32_t i = 0; i < points.size(); ++i) {
      const std::uint64_t key = key_of(points[i]);
      std::uint32_t id = first_seen.find(key);
      if (id == EdgeMap::kNone) {
        id = static_cast<std::uint32_t>(keys.size());
        first_seen.insert(key, id);
        keys.push_back(key);
      }
      cube[i] = id;
    }
    // Cube numbers along the Morton curve of their coordinates.
    std::vector<std::pair<std::uint64_t, std::uint32_t>> by_curve(keys.size());
    for (std::uint32_t id = 0; id < keys.size(); ++id) {
      const std::uint64_t x = keys[id] >> 42, y = (keys[id] >> 21) & kMask, z = keys[id] & kMask;
      if (x >= kClamp || y >= kClamp || z >= kClamp) clamped_ = true;
      by_curve[id] = {spread(x) << 2 | spread(y) << 1 | spread(z), id};
    }
    std::sort(by_curve.begin(), by_curve.end());
    std::vector<std::uint32_t> rank(keys.size());
    ids_ = EdgeMap(keys.size());
    start_.assign(keys.size() + 1, 0);
    for (std::uint32_t r = 0; r < by_curve.size(); ++r) {
      rank[by_curve[r].second] = r;
      ids_.insert(keys[by_curve[r].second], r);
    }
    for (std::uint32_t& c : cube) {
      c = rank[c];
      ++start_[c + 1];
    }
    for (std::size_t r = 1; r < start_.size(); ++r) start_[r] += start_[r - 1];
    std::vector<std::uint32_t> next(start_.begin(), start_.end() - 1);
    std::vector<std::uint32_t> new_to_old;
    assign_huge(new_to_old, points.size(), std::uint32_t{0});
    for (std::uint32_t i = 0; i < points.size(); ++i) new_to_old[next[cube[i]]++] = i;
    return new_to_old;
  }

  /// Cubes holding at least one point.
  std::size_t n_cubes() const { return start_.empty() ? 0 : start_.size() - 1; }

  /// The points in the order build() returned (kept by reference).
  void attach(const std::vector<Vec3>& points) { points_ = &points; }

  /// The k nearest points to c, nearest first, with the k-d tree's distance
  /// (the same sums as radius_query). Where points lie at one distance the tree's
  /// order decides, which the grid cannot know; a caller that skips the points for
  /// which ignored(q) holds sees the same list whatever that order when each such
  /// tie holds at most one point it keeps, and a tie at the k-th place none. True
  /// when that is so; false, out cleared, otherwise or when the search gets long.
  template <class Ignored>
  bool nearest(const Vec3& c, std::size_t k, std::vector<std::uint32_t>& out, Ignored&& ignored) const {
    out.clear();
    const std::size_t n = points_->size();
    k = std::min(k, n);
    if (k == 0) return true;
    const double tx = (c.x - origin_.x) * inv_cell_, ty = (c.y - origin_.y) * inv_cell_,
                 tz = (c.z - origin_.z) * inv_cell_;
    if (clamped_ || !(tx >= 0 && tx < 1e6 && ty >= 0 && ty < 1e6 && tz >= 0 && tz < 1e6)) return false;
    const std::int64_t qx = static_cast<std::int64_t>(tx), qy = static_cast<std::int64_t>(ty),
                       qz = static_cast<std::int64_t>(tz);
    const Vec3* p = points_->data();
    found_.clear();
    const double slack = kGridSlack * (cell_ + std::abs(c.x) + std::abs(c.y) + std::abs(c.z) + std::abs(origin_.x) +
                                 std::abs(origin_.y) + std::abs(origin_.z));
    std::size_t n_cubes = 0;  // looked up so far; past kMaxRingCubes the tree does it
    // A small patch, or nearly all of it asked for: every point, no rings.
    const bool every_point = n <= kAllPoints || 4 * k >= n;
    for (std::int64_t ring = every_point ? 33 : 0; ring <= 32; ++ring) {
      for (std::int64_t x = qx - ring; x <= qx + ring; ++x)
        for (std::int64_t y = qy - ring; y <= qy + ring; ++y) {
          // The shell only: every z on its sides, its top and bottom cube elsewhere.
          const bool side = std::abs(x - qx) == ring || std::abs(y - qy) == ring;
          const std::int64_t z_step = side || ring == 0 ? 1 : 2 * ring;
          for (std::int64_t z = qz - ring; z <= qz + ring; z += z_step) {
            if (x < 0 || y < 0 || z < 0) continue;
            if (++n_cubes > kMaxRingCubes) return false;
            const std::uint32_t id = ids_.find(pack(static_cast<std::uint64_t>(x), static_cast<std::uint64_t>(y),
                                                    static_cast<std::uint64_t>(z)));
            if (id == EdgeMap::kNone) continue;
            for (std::uint32_t i = start_[id]; i < start_[id + 1]; ++i) {
              const double dx = c.x - p[i].x, dy = c.y - p[i].y, dz = c.z - p[i].z;
              double d2 = dx * dx;
              d2 += dy * dy;
              d2 += dz * dz;
              found_.push_back({d2, i});
            }
          }
        }
      // Every point not seen yet lies outside the cubes within `ring`: farther than
      // the distance from c to that block's faces (less a margin for rounding).
      const double gap = std::min({c.x - (origin_.x + static_cast<double>(qx - ring) * cell_),
                                   origin_.x + static_cast<double>(qx + ring + 1) * cell_ - c.x,
                                   c.y - (origin_.y + static_cast<double>(qy - ring) * cell_),
                                   origin_.y + static_cast<double>(qy + ring + 1) * cell_ - c.y,
                                   c.z - (origin_.z + static_cast<double>(qz - ring) * cell_),
                                   origin_.z + static_cast<double>(qz + ring + 1) * cell_ - c.z}) -
                         slack;
      if (found_.size() == n) break;
      if (!(gap == gap)) return false;  // not a number: a degenerate grid
      if (found_.size() <= k || gap <= 0) continue;
      // The (k + 1)-th nearest so far must lie closer than any point not seen yet.
      std::nth_element(found_.begin(), found_.begin() + static_cast<std::ptrdiff_t>(k), found_.end());
      if (!(found_[k].first < gap * gap * (1 - kGridSlack))) continue;
      return take_nearest(k, out, ignored);
    }
    if (found_.size() < n) {
      if (!every_point) return false;
      for (std::uint32_t i = 0; i < n; ++i) {
        const double dx = c.x - p[i].x, dy = c.y - p[i].y, dz = c.z - p[i].z;
        double d2 = dx * dx;
        d2 += dy * dy;
        d2 += dz * dz;
        found_.push_back({d2, i});
      }
    }
    if (found_.size() > k)
      std::nth_element(found_.begin(), found_.begin() + static_cast<std::ptrdiff_t>(k), found_.end());
    return take_nearest(k, out, ignored);
  }

  /// radius_query() for the cold callers (the loop normals, once a segment): any
  /// number of points, the cubes up to kMaxRingCubes. False, out untouched, for a
  /// bigger ball.
  bool wide_radius_query(const Vec3& c, double radius, std::vector<std::uint32_t>& out) const {
    CubeRange b;
    if (!ball_cubes(c, radius, b) || b.count() > kMaxRingCubes) return false;
    b.for_each([&](std::uint64_t cube) {
      const std::uint32_t id = ids_.find(cube);
      if (id != EdgeMap::kNone) scan(c, radius * radius, start_[id], start_[id + 1], out);
    });
    return true;
  }

  /// Appends to out the indices of the points q with
  /// (c.x-q.x)^2 + (c.y-q.y)^2 + (c.z-q.z)^2 < radius^2, summed in that order: the
  /// very test of the k-d tree's radius query, so both give the same set. Returns
  /// false, out untouched, when the ball is too big for the grid (kMaxCells,
  /// kMaxPoints). O(cubes + points in them).
  bool radius_query(const Vec3& c, double radius, std::vector<std::uint32_t>& out) const {
    CubeRange b;
    if (!ball_cubes(c, radius, b) || b.count() > kMaxCells) return false;
    std::uint32_t first[kMaxCells], last[kMaxCells];
    std::uint32_t n_runs = 0, n_points = 0;
    b.for_each([&](std::uint64_t cube) {
      const std::uint32_t id = ids_.find(cube);
      if (id == EdgeMap::kNone) return;
      first[n_runs] = start_[id];
      last[n_runs] = start_[id + 1];
      n_points += last[n_runs] - first[n_runs];
      ++n_runs;
    });
    if (n_points > kMaxPoints) return false;
    // Every point is written and the count moves only for those inside: no branch
    // on the distance (a coin toss for the points near the ball's surface). The sums
    // are scan()'s, the k-d tree's, term for term; this loop is not scan() itself
    // because that version, writing at an offset, cost 1-3% of the sphere cap's
    // mesh stage (docs/performance.md, session 13).
    std::uint32_t inside[kMaxPoints];
    std::uint32_t n_inside = 0;
    const double r2 = radius * radius;
    const Vec3* p = points_->data();
    for (std::uint32_t k = 0; k < n_runs; ++k)
      for (std::uint32_t i = first[k]; i < last[k]; ++i) {
        const double dx = c.x - p[i].x, dy = c.y - p[i].y, dz = c.z - p[i].z;
        double d2 = dx * dx;
        d2 += dy * dy;
        d2 += dz * dz;
        inside[n_inside] = i;
        n_inside += d2 < r2 ? 1 : 0;
      }
    out.insert(out.end(), inside, inside + n_inside);
    return true;
  }

 private:
  // The box of the ball, widened far beyond rounding so that no point of the ball
  // falls outside its cubes; false for a ball too big to count its cubes.
  bool ball_cubes(const Vec3& c, double radius, CubeRange& b) const {
    const double m = radius * kGridSlack + kGridSlack * (std::abs(c.x) + std::abs(c.y) + std::abs(c.z)) + kNoZero;
    const double w = radius + m;
    b = {coord(c.x - w, origin_.x), coord(c.x + w, origin_.x), coord(c.y - w, origin_.y),
         coord(c.y + w, origin_.y), coord(c.z - w, origin_.z), coord(c.z + w, origin_.z)};
    return w < 1e300;
  }
  // Appends the points first .. last - 1 closer than sqrt(r2) to c (the k-d tree's
  // sums; radius_query() has a branch-free copy of this loop).
  [[gnu::always_inline]] void scan(const Vec3& c, double r2, std::uint32_t first, std::uint32_t last,
                                   std::vector<std::uint32_t>& out) const {
    const Vec3* p = points_->data();
    for (std::uint32_t i = first; i < last; ++i) {
      const double dx = c.x - p[i].x, dy = c.y - p[i].y, dz = c.z - p[i].z;
      double d2 = dx * dx;
      d2 += dy * dy;
      d2 += dz * dz;
      if (d2 < r2) out.push_back(i);
    }
  }

  // found_ holds every point within the (k + 1)-th smallest distance, its k + 1
  // smallest first (in any order): sorts those, checks the ties (see nearest()).
  template <class Ignored>
  bool take_nearest(std::size_t k, std::vector<std::uint32_t>& out, Ignored&& ignored) const {
    const std::size_t m = std::min(k + 1, found_.size());
    std::sort(found_.begin(), found_.begin() + static_cast<std::ptrdiff_t>(m));
    // Runs of equal distances among the k nearest: at most one kept point each.
    for (std::size_t i = 0; i < k;) {
      std::size_t j = i + 1, kept = ignored(found_[i].second) ? 0 : 1;
      for (; j < k && found_[j].first == found_[i].first; ++j) kept += ignored(found_[j].second) ? 0 : 1;
      if (kept > 1) return false;
      i = j;
    }
    // A run across the k-th place: every point at that distance ignored.
    if (m > k && found_[k].first == found_[k - 1].first)
      for (const auto& f : found_)
        if (f.first == found_[k - 1].first && !ignored(f.second)) return false;
    for (std::size_t i = 0; i < k; ++i) out.push_back(found_[i].second);
    return true;
  }

  static constexpr std::uint64_t kClamp = kMaxCube;
  // Bits 0, 1, 2 .. of v at bits 0, 3, 6 .. (21 bits).
  static std::uint64_t spread(std::uint64_t v) {
    v &= kMask;
    v = (v | v << 32) & 0x1f00000000ffffULL;
    v = (v | v << 16) & 0x1f0000ff0000ffULL;
    v = (v | v << 8) & 0x100f00f00f00f00fULL;
    v = (v | v << 4) & 0x10c30c30c30c30c3ULL;
    v = (v | v << 2) & 0x1249249249249249ULL;
    return v;
  }
  std::uint64_t coord(double v, double o) const { return cube_coord((v - o) * inv_cell_); }
  static constexpr std::uint64_t kMask = (std::uint64_t{1} << 21) - 1;
  static std::uint64_t pack(std::uint64_t x, std::uint64_t y, std::uint64_t z) { return pack_cube(x, y, z); }
  std::uint64_t key_of(const Vec3& p) const {
    return pack(coord(p.x, origin_.x), coord(p.y, origin_.y), coord(p.z, origin_.z));
  }

  Vec3 origin_;
  double cell_ = 1, inv_cell_ = 1;
  EdgeMap ids_;                       // packed cube coordinates -> cube number
  std::vector<std::uint32_t> start_;  // cube number -> its first point; one past the end last
  const std::vector<Vec3>* points_ = nullptr;
  bool clamped_ = false;  // some point beyond cube 2e6 - 1 on an axis: nearest() declines
  mutable std::vector<std::pair<double, std::uint32_t>> found_;  // nearest()'s scratch
};

}  // namespace sdmesh::detail
