#pragma once
/// A uniform grid of square cells over a plane patch's points, for the plane
/// mesher's disk queries (Algorithm 2, Definition 3): the points are stored cell by
/// cell, the cells row by row, so that the cells a disk meets in one row are one
/// run of memory. For well-spread points a query reads a few short runs instead of
/// walking the k-d tree; for clumped points (many points per cell) the caller uses
/// the k-d tree instead (usable()).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/grid_cell.h"
#include "core/huge_pages.h"
#include "core/predicates.h"
#include "core/tolerances.h"

namespace sdmesh::detail {

class PlaneGrid {
 public:
  /// Cells per point: about one point per cell.
  static constexpr double kCellsPerPoint = 1.0;
  /// The grid is usable when the sum over cells of (points in the cell)^2, the
  /// expected cost of a small query times n, stays below this many times n
  /// (uniform random points give about 2).
  static constexpr double kMaxCrowding = 16.0;

  /// Orders the points by cell (row by row, a cell's points in their given
  /// order); returns new -> old. Call attach() with the points permuted that way
  /// before any query. O(n + cells).
  std::vector<std::uint32_t> build(const std::vector<Vec2>& points) {
    const std::size_t n = points.size();
    double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    if (n > 0) x0 = x1 = points[0].x, y0 = y1 = points[0].y;
    for (const Vec2& p : points) {
      x0 = std::min(x0, p.x), x1 = std::max(x1, p.x);
      y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
    }
    origin_ = {x0, y0};
    const double w = x1 - x0, h = y1 - y0;
    const double target = std::max(1.0, kCellsPerPoint * static_cast<double>(n));
    double cell = std::sqrt(w) * std::sqrt(h / target);  // no underflow for tiny w * h
    // A patch of nearly collinear points: cells along its long side (at most half
    // the largest side, so that the test below keeps them).
    cell = std::max(cell, std::max(w, h) / std::min(target, kMaxSide / 2));
    nx_ = ny_ = 1;
    inv_cell_ = 0;
    if (cell > 0 && std::isfinite(cell) && std::isfinite(1 / cell)) {
      const double nx = std::floor(w / cell) + 1, ny = std::floor(h / cell) + 1;
      if (nx <= kMaxSide && ny <= kMaxSide && nx * ny <= 4 * target + 16) {
        nx_ = static_cast<int>(nx);
        ny_ = static_cast<int>(ny);
        cell_ = cell;
        inv_cell_ = 1 / cell;
      }
    }
    const std::size_t n_cells = static_cast<std::size_t>(nx_) * ny_;
    assign_huge(start_, n_cells + 1, std::uint32_t{0});
    std::vector<std::uint32_t> cell_of;
    assign_huge(cell_of, n, std::uint32_t{0});
    for (std::size_t i = 0; i < n; ++i) {
      cell_of[i] = static_cast<std::uint32_t>(row(points[i].y)) * static_cast<std::uint32_t>(nx_) +
                   static_cast<std::uint32_t>(column(points[i].x));
      ++start_[cell_of[i] + 1];
    }
    double crowding = 0;
    for (std::size_t c = 1; c <= n_cells; ++c) {
      crowding += static_cast<double>(start_[c]) * start_[c];
      start_[c] += start_[c - 1];
    }
    usable_ = crowding <= kMaxCrowding * static_cast<double>(n) + 64;
    std::vector<std::uint32_t> next(start_.begin(), start_.end() - 1);
    std::vector<std::uint32_t> new_to_old;
    assign_huge(new_to_old, n, std::uint32_t{0});
    for (std::uint32_t i = 0; i < n; ++i) new_to_old[next[cell_of[i]]++] = i;
    return new_to_old;
  }

  /// Whether small queries stay cheap (few points per cell); otherwise use a tree.
  bool usable() const { return usable_; }

  /// Number of cells; cell c holds the points build() ordered at
  /// [cell_begin(c), cell_begin(c + 1)).
  std::size_t n_cells() const { return start_.size() - 1; }
  std::uint32_t cell_begin(std::size_t c) const { return start_[c]; }

  /// The points in the order build() returned (kept by reference).
  void attach(const std::vector<Vec2>& points) { points_ = &points; }

  /// Appends to out the indices of the points q with
  /// (c.x-q.x)^2 + (c.y-q.y)^2 < radius^2, computed in that order: the very test
  /// of the k-d tree's radius query (PointIndex2), so both give the same set.
  /// O(rows + points in the cells the disk meets).
  void radius_query(const Vec2& c, double radius, std::vector<std::uint32_t>& out) const {
    for_each_in_disk(c, radius, [&out](std::uint32_t i) { out.push_back(i); });
  }

  /// Calls f(i) for the points radius_query() would append, in the same order
  /// (the plane mesher filters them as they come, with no list in between).
  template <class F>
  [[gnu::always_inline]] void for_each_in_disk(const Vec2& c, double radius, F&& f) const {
    const Vec2* p = points_->data();
    const double r2 = radius * radius;
    // Every point of the disk lies within w of c on each axis (far beyond rounding),
    // and the cell of a coordinate is monotone in it, so the cells of [c - w, c + w]
    // hold every such point.
    const double m = kGridSlack * (radius + std::abs(c.x) + std::abs(c.y)) + kNoZero;
    const double w = radius + m;
    const int cx0 = column(c.x - w), cx1 = column(c.x + w);
    const int cy0 = row(c.y - w), cy1 = row(c.y + w);
    const bool tighten = cy1 - cy0 >= 4 && inv_cell_ > 0;
    for (int cy = cy0; cy <= cy1; ++cy) {
      int a0 = cx0, a1 = cx1;
      if (tighten) {
        // The disk's width over this row's band (widened by a margin): the band's
        // nearest y to c bounds |y - c.y| from below for every point of the row.
        const double band_m = m + kGridSlack * (cell_ + std::abs(origin_.y));
        const double band_lo = origin_.y + cy * cell_ - band_m;
        const double band_hi = origin_.y + (cy + 1) * cell_ + band_m;
        const double dy = std::max({0.0, band_lo - c.y, c.y - band_hi});
        const double half = std::sqrt(std::max(0.0, w * w - dy * dy)) * (1 + kGridSlack) + m;
        a0 = std::max(cx0, column(c.x - half));
        a1 = std::min(cx1, column(c.x + half));
        if (a0 > a1) continue;
      }
      const std::size_t base = static_cast<std::size_t>(cy) * nx_;
      const std::uint32_t end = start_[base + a1 + 1];
      for (std::uint32_t i = start_[base + a0]; i < end; ++i) {
        const double dx = c.x - p[i].x, dy = c.y - p[i].y;
        double d2 = dx * dx;
        d2 += dy * dy;
        if (d2 < r2) f(i);
      }
    }
  }

 private:
  static constexpr double kMaxSide = 1 << 16;
  int column(double x) const { return clamped_cell((x - origin_.x) * inv_cell_, nx_); }
  int row(double y) const { return clamped_cell((y - origin_.y) * inv_cell_, ny_); }

  Vec2 origin_;
  double cell_ = 1, inv_cell_ = 0;
  int nx_ = 1, ny_ = 1;
  bool usable_ = true;
  std::vector<std::uint32_t> start_;  // cell (row-major) -> its first point; one past the end last
  const std::vector<Vec2>* points_ = nullptr;
};

}  // namespace sdmesh::detail
