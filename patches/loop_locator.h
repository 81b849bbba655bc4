#pragma once
/// Closed loops of segments (a .poly file's) and the innermost loop around a
/// point, for the reader's nesting of loops, holes and regions.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include <sdmesh/model.h>

namespace sdmesh::detail {

// One closed loop of segments.
struct PolyLoop {
  std::vector<std::uint32_t> points;  // v0 .. v0
  long line = 0;                      // line of its first segment
  double signed_area = 0;
};

// Finds the innermost loop around a point by ray casting (+x direction), with
// the loop edges bucketed in horizontal slabs so a query touches few edges.
// Doubles suffice here: the loops do not intersect, and the mesher checks the
// geometry later with exact predicates.
class LoopLocator {
 public:
  LoopLocator(const std::vector<Point3>& points, const std::vector<PolyLoop>& loops)
      : points_(points), loops_(loops), parity_(loops.size(), 0), seen_(loops.size(), 0) {
    std::size_t n_edges = 0;
    for (const PolyLoop& l : loops) n_edges += l.points.size() - 1;
    if (n_edges == 0) return;
    y_min_ = INFINITY;
    y_max_ = -INFINITY;
    for (const PolyLoop& l : loops) {
      for (std::uint32_t v : l.points) {
        y_min_ = std::min(y_min_, points[v].y);
        y_max_ = std::max(y_max_, points[v].y);
      }
    }
    // Halve the slab count until long edges do not blow up the index.
    n_slabs_ = std::min<std::size_t>(n_edges, std::size_t{1} << 20);
    for (;;) {
      std::size_t total = 0;
      for_each_edge([&](std::uint32_t, std::uint32_t p, std::uint32_t q) {
        total += slab(std::max(points[p].y, points[q].y)) -
                 slab(std::min(points[p].y, points[q].y)) + 1;
      });
      if (n_slabs_ == 1 || total <= 16 * n_edges) break;
      n_slabs_ /= 2;
    }
    start_.assign(n_slabs_ + 1, 0);
    for_each_edge([&](std::uint32_t, std::uint32_t p, std::uint32_t q) {
      const auto [lo, hi] = slab_range(p, q);
      for (std::size_t b = lo; b <= hi; ++b) ++start_[b + 1];
    });
    for (std::size_t b = 0; b < n_slabs_; ++b) start_[b + 1] += start_[b];
    edges_.resize(start_[n_slabs_]);
    std::vector<std::size_t> fill(start_.begin(), start_.end() - 1);
    for_each_edge([&](std::uint32_t loop, std::uint32_t p, std::uint32_t q) {
      const auto [lo, hi] = slab_range(p, q);
      for (std::size_t b = lo; b <= hi; ++b) edges_[fill[b]++] = Edge{p, q, loop};
    });
  }

  /// The innermost loop (smallest |area|) whose inside holds (x, y), skipping
  /// loop skip; -1 when none does.
  long innermost(double x, double y, long skip = -1) {
    return innermost_if(x, y, [skip](std::uint32_t l) { return static_cast<long>(l) == skip; });
  }

  /// The same, skipping every loop l that skip(l) is true for.
  template <class Skip>
  long innermost_if(double x, double y, Skip&& skip) {
    if (edges_.empty() || !(y >= y_min_ && y <= y_max_)) return -1;
    const std::size_t b = slab(y);
    touched_.clear();
    for (std::size_t e = start_[b]; e < start_[b + 1]; ++e) {
      const Edge& edge = edges_[e];
      const Point3& p = points_[edge.p];
      const Point3& q = points_[edge.q];
      // Half-open in y, so a ray through a vertex counts it once.
      if ((p.y > y) != (q.y > y)) {
        const double xc = p.x + (y - p.y) * (q.x - p.x) / (q.y - p.y);
        if (x < xc) {
          if (!seen_[edge.loop]) {
            seen_[edge.loop] = 1;
            touched_.push_back(edge.loop);
          }
          parity_[edge.loop] ^= 1;
        }
      }
    }
    long best = -1;
    for (std::uint32_t l : touched_) {
      if (parity_[l] && !skip(l) &&
          (best < 0 || std::fabs(loops_[l].signed_area) <
                           std::fabs(loops_[static_cast<std::size_t>(best)].signed_area))) {
        best = static_cast<long>(l);
      }
      parity_[l] = 0;
      seen_[l] = 0;
    }
    return best;
  }

 private:
  struct Edge {
    std::uint32_t p, q, loop;
  };

  template <class F>
  void for_each_edge(F f) const {
    for (std::size_t l = 0; l < loops_.size(); ++l) {
      const std::vector<std::uint32_t>& v = loops_[l].points;
      for (std::size_t i = 0; i + 1 < v.size(); ++i) f(static_cast<std::uint32_t>(l), v[i], v[i + 1]);
    }
  }

  std::size_t slab(double y) const {
    if (!(y_max_ > y_min_)) return 0;
    const double t = (y - y_min_) / (y_max_ - y_min_) * static_cast<double>(n_slabs_);
    if (!(t > 0)) return 0;
    return std::min(static_cast<std::size_t>(t), n_slabs_ - 1);
  }

  std::pair<std::size_t, std::size_t> slab_range(std::uint32_t p, std::uint32_t q) const {
    const double y0 = points_[p].y, y1 = points_[q].y;
    return {slab(std::min(y0, y1)), slab(std::max(y0, y1))};
  }

  const std::vector<Point3>& points_;
  const std::vector<PolyLoop>& loops_;
  double y_min_ = 0, y_max_ = 0;
  std::size_t n_slabs_ = 1;
  std::vector<std::size_t> start_;
  std::vector<Edge> edges_;
  std::vector<std::uint8_t> parity_;  // per loop: crossings so far, mod 2
  std::vector<std::uint8_t> seen_;    // per loop: listed in touched_
  std::vector<std::uint32_t> touched_;
};

}  // namespace sdmesh::detail
