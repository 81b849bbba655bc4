#include "patches/plane_domain.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <memory>
#include <string>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_invoke.h>

#include <sdmesh/error.h>

#include "core/edge_map.h"
#include "core/grid_cell.h"
#include "patches/local_segments.h"
#include "core/plane_grid.h"
#include "core/tolerances.h"

namespace sdmesh::detail {
namespace {

long line_of(const std::vector<long>& lines, std::size_t i) {
  return i < lines.size() ? lines[i] : 0;
}

std::string pt(std::uint32_t i) { return "point " + std::to_string(i); }

// Cells over the segments' box, for the "inside the domain" check of many points:
// a cell that no segment's box meets holds a rectangle of the plane (the cell of
// a coordinate is monotone in it, clamped at the border) that no segment enters,
// so its points share one winding number and none lies on a segment: the first
// of its points asked answers for the rest. Points in other cells are asked of
// the winding index one by one. Exact, and the same answers in any order.
class ClearCells {
 public:
  static constexpr std::uint8_t kUnknown = 0, kInside = 1, kOutside = 2, kMet = 3;

  ClearCells(const std::vector<Vec2>& points, const std::vector<std::array<std::uint32_t, 2>>& segments,
             std::size_t n_queries) {
    if (segments.empty() || n_queries < 1024) return;
    double x0 = points[segments[0][0]].x, x1 = x0, y0 = points[segments[0][0]].y, y1 = y0;
    for (const auto& s : segments)
      for (std::uint32_t v : s) {
        x0 = std::min(x0, points[v].x), x1 = std::max(x1, points[v].x);
        y0 = std::min(y0, points[v].y), y1 = std::max(y1, points[v].y);
      }
    const double w = x1 - x0, h = y1 - y0;
    const double target = std::min(static_cast<double>(n_queries) / 4, double{1 << 22});
    const double cell = std::sqrt(w) * std::sqrt(h / target);
    if (!(cell > 0) || !std::isfinite(cell) || !std::isfinite(1 / cell)) return;
    const double nx = std::floor(w / cell) + 1, ny = std::floor(h / cell) + 1;
    if (nx > (1 << 15) || ny > (1 << 15)) return;
    nx_ = static_cast<int>(nx), ny_ = static_cast<int>(ny);
    origin_ = {x0, y0};
    inv_cell_ = 1 / cell;
    const std::size_t n_cells = static_cast<std::size_t>(nx_) * ny_;
    state_.reset(new std::atomic<std::uint8_t>[n_cells]());
    // Each segment's box, cell by cell; a few long segments over much of the box
    // make the cells useless: then every point is asked.
    std::size_t work = 0;
    for (const auto& s : segments) {
      const Vec2 &u = points[s[0]], &v = points[s[1]];
      const int cx0 = column(std::min(u.x, v.x)), cx1 = column(std::max(u.x, v.x));
      const int cy0 = row(std::min(u.y, v.y)), cy1 = row(std::max(u.y, v.y));
      work += static_cast<std::size_t>(cx1 - cx0 + 1) * (cy1 - cy0 + 1);
      if (work > 2 * n_cells + 16 * segments.size()) {
        state_.reset();
        return;
      }
      for (int cy = cy0; cy <= cy1; ++cy)
        for (int cx = cx0; cx <= cx1; ++cx)
          state_[static_cast<std::size_t>(cy) * nx_ + cx].store(kMet, std::memory_order_relaxed);
    }
  }

  /// Whether q lies outside the domain or on its boundary; ask(q) answers that for
  /// one point (the winding index).
  template <class Ask>
  bool outside(const Vec2& q, Ask&& ask) const {
    if (!state_) return ask(q);
    std::atomic<std::uint8_t>& st = state_[static_cast<std::size_t>(row(q.y)) * nx_ + column(q.x)];
    const std::uint8_t known = st.load(std::memory_order_relaxed);
    if (known == kInside || known == kOutside) return known == kOutside;
    const bool out = ask(q);
    if (known == kUnknown) st.store(out ? kOutside : kInside, std::memory_order_relaxed);
    return out;
  }

 private:
  int column(double x) const { return clamped_cell((x - origin_.x) * inv_cell_, nx_); }
  int row(double y) const { return clamped_cell((y - origin_.y) * inv_cell_, ny_); }

  Vec2 origin_;
  double inv_cell_ = 0;
  int nx_ = 1, ny_ = 1;
  std::unique_ptr<std::atomic<std::uint8_t>[]> state_;  // per cell; null: no cells
};

}  // namespace

WindingIndex::WindingIndex(const std::vector<Vec2>& points,
                           const std::vector<std::array<std::uint32_t, 2>>& segments)
    : points_(points), segments_(segments) {
  double y1 = 0;
  bool first = true;
  for (const auto& s : segments) {
    for (std::uint32_t v : s) {
      if (first) y0_ = y1 = points[v].y, first = false;
      y0_ = std::min(y0_, points[v].y);
      y1 = std::max(y1, points[v].y);
    }
  }
  n_bands_ = static_cast<int>(std::clamp<std::size_t>(segments.size() / 2, 1, 1 << 20));
  const double h = y1 - y0_;
  inv_band_ = h > 0 ? n_bands_ / h : 0;
  // Counting sort of (band, segment) items.
  std::vector<std::uint32_t> count(n_bands_ + 1, 0);
  auto range = [&](const std::array<std::uint32_t, 2>& s, int& b0, int& b1) {
    const double ya = points[s[0]].y, yb = points[s[1]].y;
    b0 = band_of(std::min(ya, yb));
    b1 = band_of(std::max(ya, yb));
  };
  for (const auto& s : segments) {
    int b0, b1;
    range(s, b0, b1);
    for (int b = b0; b <= b1; ++b) ++count[b + 1];
  }
  band_start_.assign(n_bands_ + 1, 0);
  for (int b = 0; b < n_bands_; ++b) band_start_[b + 1] = band_start_[b] + count[b + 1];
  band_items_.resize(band_start_[n_bands_]);
  std::vector<std::uint32_t> fill(band_start_.begin(), band_start_.end() - 1);
  for (std::uint32_t i = 0; i < segments.size(); ++i) {
    int b0, b1;
    range(segments[i], b0, b1);
    for (int b = b0; b <= b1; ++b) band_items_[fill[b]++] = i;
  }
}

int WindingIndex::band_of(double y) const {
  const double b = std::floor((y - y0_) * inv_band_);
  return static_cast<int>(std::clamp(b, 0.0, static_cast<double>(n_bands_ - 1)));
}

PlanePatch make_plane_patch(const PreparedModel& prepared, std::size_t p) {
  const Model& model = *prepared.model;
  const std::string& file = model.source.file;
  const long patch_line = line_of(model.source.patch_line, p);
  auto fail = [&](long line, const std::string& what) -> void {
    throw InputError(file, line, "patch " + std::to_string(p) + ": " + what);
  };

  PlanePatch out;
  PlaneProblem& prob = out.problem;
  const auto& loops = prepared.loops[p];
  std::size_t n_loop = 0;
  for (const auto& loop : loops) n_loop += loop.size();
  const auto& embedded = prepared.embedded[p];
  EdgeMap on_loop(n_loop + 2 * embedded.size());  // model index -> local index, loop and curve points
  out.global.reserve(n_loop + prepared.interior[p].size());
  prob.points.reserve(n_loop + prepared.interior[p].size());
  auto add_point = [&](std::uint32_t g) {
    out.global.push_back(g);
    prob.points.push_back({model.points[g].x, model.points[g].y});
  };
  for (const auto& loop : loops) {
    std::vector<std::uint32_t> local;
    local.reserve(loop.size());
    for (std::uint32_t g : loop) {
      if (on_loop.find(g) != EdgeMap::kNone)
        fail(patch_line, pt(g) + " occurs twice on the patch's loops; plane loops must be simple");
      on_loop.insert(g, static_cast<std::uint32_t>(out.global.size()));
      local.push_back(static_cast<std::uint32_t>(out.global.size()));
      add_point(g);
    }
    if (local.size() < 3) fail(patch_line, "a loop has fewer than 3 points");
    prob.loops.push_back(std::move(local));
  }
  const std::uint32_t n_loop_points = static_cast<std::uint32_t>(out.global.size());
  // The embedded curves' points (once each, where chains meet or close), then the
  // constraints in local indices.
  prob.constraints = local_segments(embedded, on_loop, out.global, add_point);
  const std::uint32_t n_curve_points = static_cast<std::uint32_t>(out.global.size());
  {
    // The interior points, copied in parallel blocks (most of a big patch).
    const auto& interior = prepared.interior[p];
    const std::size_t first = out.global.size();
    out.global.resize(first + interior.size());
    prob.points.resize(first + interior.size());
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, interior.size(), 1 << 16),
                      [&](const tbb::blocked_range<std::size_t>& r) {
                        for (std::size_t i = r.begin(); i < r.end(); ++i) {
                          const std::uint32_t g = interior[i];
                          out.global[first + i] = g;
                          prob.points[first + i] = {model.points[g].x, model.points[g].y};
                        }
                      });
  }
  const auto& P = prob.points;
  const std::uint32_t n = static_cast<std::uint32_t>(P.size());

  // The checks below read the points only and throw the first fault they find:
  // the distinct points on one task, the loops, constraints and interior points on
  // another (itself parallel), and of two faults the distinct points' is reported,
  // as when they ran one after the other.
  auto check_distinct = [&] {
    // Distinct points. Equal points fall in one grid cell, so comparing the points
    // of each cell finds every pair in O(n) while the grid is usable; only where that
    // finds one, or the points are too clumped for the grid, sort by coordinates and
    // compare neighbours (which names the pair).
    bool sort_check = true;
    {
      PlaneGrid grid;
      const std::vector<std::uint32_t> order = grid.build(P);
      if (grid.usable()) {
        sort_check = false;
        for (std::size_t c = 0; c < grid.n_cells() && !sort_check; ++c) {
          const std::uint32_t end = grid.cell_begin(c + 1);
          for (std::uint32_t i = grid.cell_begin(c); i + 1 < end && !sort_check; ++i) {
            const Vec2& u = P[order[i]];
            for (std::uint32_t j = i + 1; j < end; ++j)
              if (u.x == P[order[j]].x && u.y == P[order[j]].y) sort_check = true;
          }
        }
      }
    }
    if (sort_check) {
      std::vector<std::uint32_t> order(n);
      for (std::uint32_t i = 0; i < n; ++i) order[i] = i;
      std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
        return P[a].x != P[b].x ? P[a].x < P[b].x : (P[a].y != P[b].y ? P[a].y < P[b].y : a < b);
      });
      for (std::uint32_t k = 1; k < n; ++k) {
        const std::uint32_t a = order[k - 1], b = order[k];
        if (P[a].x == P[b].x && P[a].y == P[b].y) {
          const std::uint32_t ga = std::min(out.global[a], out.global[b]);
          const std::uint32_t gb = std::max(out.global[a], out.global[b]);
          throw InputError(file, line_of(model.source.point_line, gb),
                           pt(gb) + " has the same coordinates as " + pt(ga) +
                               " (as seen in the plane z = 0)");
        }
      }
    }
  };
  auto check_domain = [&] {
    // Loop segments, and which loop each belongs to.
    std::vector<std::array<std::uint32_t, 2>> segs;
    std::vector<std::uint32_t> seg_loop;
    for (std::uint32_t l = 0; l < prob.loops.size(); ++l) {
      const auto& loop = prob.loops[l];
      for (std::size_t i = 0; i < loop.size(); ++i) {
        segs.push_back({loop[i], loop[(i + 1) % loop.size()]});
        seg_loop.push_back(l);
      }
    }

    // No two loop segments cross or touch, except consecutive ones at their shared
    // point (and those must not fold back onto each other); a constraint crosses or
    // touches no segment but at a shared end point (and does not run along a segment
    // from it), and passes through no point. Grid of segment boxes.
    {
      const std::size_t n_segs = segs.size();
      std::vector<std::array<std::uint32_t, 2>> all = segs;
      all.insert(all.end(), prob.constraints.begin(), prob.constraints.end());
      double x0 = P[0].x, x1 = P[0].x, y0 = P[0].y, y1 = P[0].y, total = 0;
      for (const auto& s : all) {
        for (std::uint32_t v : s) {
          x0 = std::min(x0, P[v].x), x1 = std::max(x1, P[v].x);
          y0 = std::min(y0, P[v].y), y1 = std::max(y1, P[v].y);
        }
        total += std::hypot(P[s[1]].x - P[s[0]].x, P[s[1]].y - P[s[0]].y);
      }
      const double cell = std::max({2 * total / all.size(), (x1 - x0) / 2048, (y1 - y0) / 2048,
                                    kNoZero});
      const int nx = std::max(1, static_cast<int>(std::ceil((x1 - x0) / cell)) + 1);
      const int ny = std::max(1, static_cast<int>(std::ceil((y1 - y0) / cell)) + 1);
      std::vector<std::vector<std::uint32_t>> grid(static_cast<std::size_t>(nx) * ny);
      auto cx = [&](double x) { return std::clamp(static_cast<int>((x - x0) / cell), 0, nx - 1); };
      auto cy = [&](double y) { return std::clamp(static_cast<int>((y - y0) / cell), 0, ny - 1); };
      auto touches = [&](std::uint32_t i, std::uint32_t j) {
        const auto &s = all[i], &t = all[j];
        const Vec2 &a = P[s[0]], &b = P[s[1]], &c = P[t[0]], &d = P[t[1]];
        if (i >= n_segs || j >= n_segs) {
          // A constraint: sharing an end point (either way round) is fine unless the
          // two run along each other from it.
          for (int k = 0; k < 2; ++k)
            for (int m = 0; m < 2; ++m)
              if (s[k] == t[m]) {
                if (s[1 - k] == t[1 - m]) return true;  // the same segment twice
                const Vec2 &shared = P[s[k]], &u = P[s[1 - k]], &v = P[t[1 - m]];
                return orient2d(shared, u, v) == 0 && dot_sign(shared, u, shared, v) > 0;
              }
        }
        const bool adjacent = s[1] == t[0] || s[0] == t[1];
        if (adjacent && i < n_segs && j < n_segs) {
          // Shared point: only a fold-back (collinear, turning back) is an overlap.
          const Vec2& shared = s[1] == t[0] ? b : a;
          const Vec2& sa = s[1] == t[0] ? a : b;
          const Vec2& tb = s[1] == t[0] ? d : c;
          if (s[1] == t[0] && s[0] == t[1]) return true;  // a two-segment loop
          return orient2d(sa, shared, tb) == 0 && dot_sign(shared, sa, shared, tb) > 0;
        }
        const int o1 = orient2d(a, b, c), o2 = orient2d(a, b, d);
        const int o3 = orient2d(c, d, a), o4 = orient2d(c, d, b);
        if (o1 * o2 < 0 && o3 * o4 < 0) return true;
        auto on = [&](const Vec2& u, const Vec2& v, const Vec2& q, int o) {
          return o == 0 && std::min(u.x, v.x) <= q.x && q.x <= std::max(u.x, v.x) &&
                 std::min(u.y, v.y) <= q.y && q.y <= std::max(u.y, v.y);
        };
        return on(a, b, c, o1) || on(a, b, d, o2) || on(c, d, a, o3) || on(c, d, b, o4);
      };
      std::vector<std::uint32_t> last_checked(all.size(), ~std::uint32_t{0});
      for (std::uint32_t i = 0; i < all.size(); ++i) {
        const Vec2 &a = P[all[i][0]], &b = P[all[i][1]];
        const int gx0 = cx(std::min(a.x, b.x)), gx1 = cx(std::max(a.x, b.x));
        const int gy0 = cy(std::min(a.y, b.y)), gy1 = cy(std::max(a.y, b.y));
        for (int gy = gy0; gy <= gy1; ++gy) {
          for (int gx = gx0; gx <= gx1; ++gx) {
            auto& cellv = grid[static_cast<std::size_t>(gy) * nx + gx];
            for (std::uint32_t j : cellv) {
              if (last_checked[j] == i) continue;
              last_checked[j] = i;
              if (touches(i, j)) {
                const auto &s = all[i], &t = all[j];
                const auto name = [&](std::uint32_t k, const std::array<std::uint32_t, 2>& e) {
                  return std::string(k < n_segs ? "loop segment " : "embedded segment ") +
                         std::to_string(out.global[e[0]]) + "-" + std::to_string(out.global[e[1]]);
                };
                if (i < n_segs && j < n_segs)
                  fail(patch_line, "loop segments " + std::to_string(out.global[s[0]]) + "-" +
                                       std::to_string(out.global[s[1]]) + " and " + std::to_string(out.global[t[0]]) +
                                       "-" + std::to_string(out.global[t[1]]) +
                                       " intersect; loops must be simple and disjoint");
                fail(patch_line, name(j, t) + " and " + name(i, s) +
                                     " intersect; segments may meet only at their end points");
              }
            }
            cellv.push_back(i);
          }
        }
      }
      // No interior point on a constraint (its end points are curve points).
      for (std::uint32_t q = n_curve_points; q < n && n_segs < all.size(); ++q) {
        for (std::uint32_t j : grid[static_cast<std::size_t>(cy(P[q].y)) * nx + cx(P[q].x)]) {
          if (j < n_segs) continue;
          const Vec2 &a = P[all[j][0]], &b = P[all[j][1]];
          if (orient2d(a, b, P[q]) == 0 && std::min(a.x, b.x) <= P[q].x && P[q].x <= std::max(a.x, b.x) &&
              std::min(a.y, b.y) <= P[q].y && P[q].y <= std::max(a.y, b.y))
            throw InputError(file, line_of(model.source.point_line, out.global[q]),
                             "embedded segment " + std::to_string(out.global[all[j][0]]) + "-" +
                                 std::to_string(out.global[all[j][1]]) + " passes through " + pt(out.global[q]) +
                                 "; put the point on the curve (owner -1) or move it");
        }
      }
    }

    // Orientation and nesting: a counter-clockwise loop must lie outside every other
    // loop's winding (0), a clockwise one inside exactly one more outer than holes
    // (1), so that the domain (winding 1) lies left of every segment.
    std::vector<long double> area2(prob.loops.size(), 0);
    for (std::uint32_t l = 0; l < prob.loops.size(); ++l) {
      const auto& loop = prob.loops[l];
      const Vec2& o = P[loop[0]];
      for (std::size_t i = 1; i + 1 < loop.size(); ++i) {
        const Vec2 &u = P[loop[i]], &v = P[loop[i + 1]];
        area2[l] += static_cast<long double>(u.x - o.x) * (v.y - o.y) -
                    static_cast<long double>(u.y - o.y) * (v.x - o.x);
      }
      if (area2[l] == 0) fail(patch_line, "loop " + std::to_string(l + 1) + " encloses no area");
    }
    // A patch whose loops all run the other way has its normal along -z: mesh it with
    // the loops reversed, then reverse its triangles (PlanePatch::reversed), so that
    // every triangle is counter-clockwise seen from the patch's own normal.
    if (std::none_of(area2.begin(), area2.end(), [](long double a) { return a > 0; })) {
      out.reversed = true;
      for (auto& loop : prob.loops) std::reverse(loop.begin() + 1, loop.end());
      for (auto& s : segs) std::swap(s[0], s[1]);
      for (auto& a : area2) a = -a;
    }
    WindingIndex winding(P, segs);
    double total_area = 0;
    for (std::uint32_t l = 0; l < prob.loops.size(); ++l) {
      total_area += static_cast<double>(area2[l] / 2);
      bool on = false;
      const int w = winding.winding(P[prob.loops[l][0]], on, [&](std::uint32_t s) { return seg_loop[s] == l; });
      const bool ccw = area2[l] > 0;
      if (ccw && w != 0)
        fail(patch_line, "outer (counter-clockwise) loop " + std::to_string(l + 1) +
                             " lies inside another loop; a hole must run clockwise");
      if (!ccw && w != 1)
        fail(patch_line, "hole (clockwise) loop " + std::to_string(l + 1) +
                             " lies outside its outer loop (or inside another hole); holes run clockwise inside"
                             " a counter-clockwise outer loop");
    }
    out.area = total_area;

    // Interior and embedded-curve points strictly inside the domain: in parallel
    // blocks, each stopping at its first point outside, and the least such point
    // reported (the one a serial scan meets first).
    const ClearCells clear(P, segs, n - n_loop_points);
    auto outside = [&](std::uint32_t i) {
      return clear.outside(P[i], [&](const Vec2& q) {
        bool on = false;
        return winding.winding(q, on, [](std::uint32_t) { return false; }) != 1 || on;
      });
    };
    std::atomic<std::uint32_t> first_outside{n};
    tbb::parallel_for(tbb::blocked_range<std::uint32_t>(n_loop_points, n, 1 << 14),
                      [&](const tbb::blocked_range<std::uint32_t>& r) {
                        for (std::uint32_t i = r.begin(); i < r.end(); ++i) {
                          if (i >= first_outside.load(std::memory_order_relaxed)) return;
                          if (!outside(i)) continue;
                          std::uint32_t seen = first_outside.load(std::memory_order_relaxed);
                          while (i < seen && !first_outside.compare_exchange_weak(seen, i, std::memory_order_relaxed)) {
                          }
                          return;
                        }
                      });
    if (first_outside.load() < n) {
      const std::uint32_t i = first_outside.load();
      bool on = false;
      const int w = winding.winding(P[i], on, [](std::uint32_t) { return false; });
      const std::uint32_t g = out.global[i];
      if (on)
        throw InputError(file, line_of(model.source.point_line, g),
                         pt(g) + " of patch " + std::to_string(p) + " lies on a boundary segment");
      if (w != 1)
        throw InputError(file, line_of(model.source.point_line, g),
                         pt(g) + " of patch " + std::to_string(p) +
                             " lies outside the domain (outside its outer loop or inside a hole); every point"
                             " must become a mesh vertex");
    }
  };
  // A check's fault, caught on its own task.
  auto fault_of = [](const auto& check) -> std::exception_ptr {
    try {
      check();
    } catch (...) {
      return std::current_exception();
    }
    return nullptr;
  };
  std::exception_ptr distinct_fault, domain_fault;
  tbb::parallel_invoke([&] { distinct_fault = fault_of(check_distinct); },
                       [&] { domain_fault = fault_of(check_domain); });
  if (distinct_fault) std::rethrow_exception(distinct_fault);
  if (domain_fault) std::rethrow_exception(domain_fault);
  return out;
}

}  // namespace sdmesh::detail
