#include "core/plane_mesher.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <memory>

#include "core/front.h"
#include "core/huge_pages.h"
#include "core/plane_grid.h"
#include "core/spatial_index.h"
#include "core/tolerances.h"

namespace sdmesh::detail {
namespace {

// kQueryInflation, kInitialRadius and kMaxRadiusGrowths: core/tolerances.h. D_r
// doubles from 0.8|AB| and is complete once r > 2 * diameter, which takes at most
// 60 doublings unless |AB| is below 2^-58 of the patch or the diameter overflowed
// (coordinates near the largest double); then the step goes complete at
// kMaxRadiusGrowths instead of doubling r towards infinity.

class PlaneMesher {
 public:
  PlaneMesher(const PlaneProblem& problem, PlaneStats& stats, const std::atomic<bool>* cancel,
              std::atomic<std::size_t>* placed = nullptr)
      : pts_(order_points(problem.points, grid_, original_)),
        front_(pts_, 64 + 4 * static_cast<std::size_t>(std::sqrt(pts_.size()))),
        stats_(stats),
        cancel_(cancel),
        placed_(placed) {
    // Work in the grid's cell order, or the k-d tree's leaf order where the points
    // are too clumped for the grid (queries then read neighbouring memory);
    // original_ maps back, and ties are broken by the original index.
    if (!grid_.usable()) {
      index_ = std::make_unique<PointIndex2>(pts_);
      original_ = index_->reorder_to_tree(pts_);
    } else {
      grid_.attach(pts_);
    }
    std::vector<std::uint32_t> renamed(pts_.size());
    for (std::uint32_t i = 0; i < pts_.size(); ++i) renamed[original_[i]] = i;
    double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    if (!pts_.empty()) {
      x0 = x1 = pts_[0].x;
      y0 = y1 = pts_[0].y;
    }
    for (const Vec2& p : pts_) {
      x0 = std::min(x0, p.x), x1 = std::max(x1, p.x);
      y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
    }
    diameter_ = std::hypot(x1 - x0, y1 - y0);
    center_ = {0.5 * (x0 + x1), 0.5 * (y0 + y1)};
    // Absolute slack for the query radius: a few units in the last place of the
    // largest coordinate, so that rounding never drops a point on the disk.
    tiny_ = kRadiusUlps *
            std::max({std::abs(x0), std::abs(x1), std::abs(y0), std::abs(y1), diameter_});
    for (const auto& loop : problem.loops) {
      for (std::size_t i = 0; i < loop.size(); ++i) {
        const std::uint32_t a = renamed[loop[i]], b = renamed[loop[(i + 1) % loop.size()]];
        front_.insert(a, b, /*delaunay=*/false);  // (4): S_ND^0 = S
      }
    }
    // A constraint inside the domain is a front segment each way: the front runs
    // along both of its sides, and no triangle crosses it (conditions 12-13).
    for (const auto& c : problem.constraints) {
      front_.insert(renamed[c[0]], renamed[c[1]], /*delaunay=*/false);
      front_.insert(renamed[c[1]], renamed[c[0]], /*delaunay=*/false);
    }
  }

  // The points in the grid's cell order (original: new -> given), or as given when
  // the grid is not usable (the constructor then orders them by the k-d tree).
  static std::vector<Vec2> order_points(const std::vector<Vec2>& given, PlaneGrid& grid,
                                        std::vector<std::uint32_t>& original) {
    original = grid.build(given);
    if (!grid.usable()) return given;
    std::vector<Vec2> pts;
    assign_huge(pts, given.size(), Vec2{});
    for (std::size_t i = 0; i < pts.size(); ++i) pts[i] = given[original[i]];
    return pts;
  }

  // Definition 3's query: f(q) for every point q closer than radius to c (a
  // superset where rounding decides; the same points in the same order from either
  // source).
  template <class F>
  [[gnu::always_inline]] void for_each_in_disk(const Vec2& c, double radius, F&& f) {
    if (extent_) extent_->add(extent_->axis == 0 ? c.x : c.y, radius);
    if (!index_) return grid_.for_each_in_disk(c, radius, f);
    seen_.clear();
    index_->radius_query(c, radius, seen_);
    for (std::uint32_t q : seen_) f(q);
  }

  // twins (may be null): per half-edge 3 f + k (triangle f's corner k to corner
  // k + 1), the half-edge the other way in the triangle across it, or kNoTwin where
  // that is no triangle of the front's (a loop or constraint side); left empty
  // where the front's invariants broke (Front::n_replaced()).
  std::vector<std::array<std::uint32_t, 3>> run(std::vector<std::uint32_t>* twins = nullptr) {
    triangles_.reserve(2 * pts_.size());
    advise_huge_pages(triangles_.data(), triangles_.capacity() * sizeof(triangles_[0]));
    // Bound: every front step makes one triangle or throws (step()), and a
    // triangulation of n points has fewer than 2n triangles: at most 2n + 3 steps.
    const std::size_t max_triangles = 2 * pts_.size() + 2;
    if (twins) twins_.start(max_triangles);
    Segment s;
    while (front_.next(s)) {
      if ((++stats_.n_steps & 255) == 0) {
        if (cancel_ && cancel_->load(std::memory_order_relaxed)) throw CancelledError();
        report_placed();
      }
      step(s.a, s.b);
      if (triangles_.size() > max_triangles)
        throw FrontError(original_[s.a], original_[s.b],
                         "more triangles than a triangulation of the points can have", front_left());
    }
    report_placed();
    for (auto& t : triangles_)
      for (auto& v : t) v = original_[v];
    if (twins) twins_.hand_over(*twins, front_.n_replaced() == 0, triangles_.size());
    return std::move(triangles_);
  }

 private:
  // The points the front met since the last report, to the caller's counter.
  void report_placed() { placed_.report(front_.n_met()); }

  // What is left of the front, in the problem's indices (for --debug-front).
  std::vector<std::array<std::uint32_t, 2>> front_left() const {
    std::vector<std::array<std::uint32_t, 2>> out;
    for (const Segment& s : front_.segments()) out.push_back({original_[s.a], original_[s.b]});
    return out;
  }

  // A point may be a candidate while it is unused or still on the front (Sigma^i).
  bool is_available(std::uint32_t v) const { return front_.available(v); }

  // Whether the part left of AB of the circle through A, B, P (P strictly left of
  // AB) lies inside D_r, the disk through A and B whose center is v_r to the left
  // of AB's midpoint: the circle's center v coordinate (P-A).(P-B) / (2 pv), pv =
  // ((B-A) x (P-A)) / |AB|, is at most v_r. A certificate, never a guess: the dot
  // and cross products carry their rounding bounds, and an uncertain answer is
  // "no" (the disk then grows, up to the complete query, which needs none).
  // (A floating-point center_v, off by far more than its size for a nearly
  // collinear P, once certified a circle that reached past the disk.)
  static bool circle_within(const Vec2& A, const Vec2& B, const Vec2& P, double len, double v_r) {
    constexpr double e = kFilterUlps;
    const double pax = P.x - A.x, pay = P.y - A.y, pbx = P.x - B.x, pby = P.y - B.y;
    const double bax = B.x - A.x, bay = B.y - A.y;
    const double dot = pax * pbx + pay * pby;
    const double dot_hi = dot + e * (std::abs(pax * pbx) + std::abs(pay * pby));
    if (dot_hi <= 0) return true;  // the circle's left part lies within AB's half-disk
    const double cross = bax * pay - bay * pax;
    const double cross_lo = cross - e * (std::abs(bax * pay) + std::abs(bay * pax));
    if (!(cross_lo > 0)) return false;
    return dot_hi * len * (1 + e) <= 2 * v_r * cross_lo * (1 - e);
  }

  // The minimal candidate class by the circle order (Theorem 1, decided by the
  // exact incircle test), then the singular-case rule: the largest v coordinate
  // (largest smallest angle), then the smallest index. Returns the position in
  // cand_ and reports whether the class had several points.
  std::size_t choose(const Vec2& A, const Vec2& B, bool& singular) const {
    std::size_t best = 0;
    bool tie = false;
    for (std::size_t i = 1; i < cand_.size(); ++i) {
      const Vec2& P = pts_[cand_[best]];
      const Vec2& Q = pts_[cand_[i]];
      const int s = incircle(A, B, P, Q);  // > 0: Q inside K_ABP, so Q precedes P
      if (s > 0) {
        best = i;
        tie = false;
      } else if (s == 0) {
        tie = true;
        // Same circle: the larger v (distance from AB) wins, then the smaller index.
        const int c = cross_sign(A, B, P, Q);  // (B-A) x (Q-P) > 0: Q farther left
        if (c > 0 || (c == 0 && original_[cand_[i]] < original_[cand_[best]])) best = i;
      }
    }
    singular = tie;
    return best;
  }

  // Conditions 12-13, made complete: no available point in the closed triangle
  // ABP except its corners, and no front segment crossing AP or BP.
  // Only a point refused earlier in this step can lie in the triangle: every
  // available point left of AB that the disk holds is a candidate or refused, P
  // precedes every candidate in the circle order (no candidate lies strictly
  // inside the circle ABP), and the closed triangle less its corners lies strictly
  // inside that circle. The circle lies within the disk (apex() checks it before
  // calling, or the disk is the whole patch), so the refused points are all there
  // is to test.
  bool acceptable(std::uint32_t a, std::uint32_t b, std::uint32_t p) {
    const Vec2 &A = pts_[a], &B = pts_[b], &P = pts_[p];
    for (std::uint32_t q : rejected_) {
      const Vec2& Q = pts_[q];
      if (orient2d_inline(B, P, Q) >= 0 && orient2d_inline(P, A, Q) >= 0) return false;  // Q in ABP
    }
    const Vec2 lo{std::min({A.x, B.x, P.x}), std::min({A.y, B.y, P.y})};
    const Vec2 hi{std::max({A.x, B.x, P.x}), std::max({A.y, B.y, P.y})};
    // One side is enough: a front segment that crosses AP or BP and has no end at A
    // crosses AP (below); one with an end at A can only cross BP.
    bool crossing = false;
    front_.for_each_near(lo, hi, [&](const Segment& e) {
      if (crossing) return;
      crossing = e.a == a || e.b == a ? crosses(b, p, e) : crosses(a, p, e);
    });
    return !crossing;
  }
  // Why one side is enough. Let EF be a front segment with no end at A, B or P that
  // properly crosses BP at X. Past X it runs inside the triangle, and it must leave
  // the closed triangle again, since E and F lie outside it (an available point in
  // it was refused above). It cannot leave through B or P (no point lies inside a
  // front segment), nor through AB (two front segments never meet but at shared
  // ends), nor end on BP: so it properly crosses AP. The same holds with A and B
  // exchanged; so an EF with an end at B (not at A or P) crosses BP only where it
  // crosses AP, and AP is the side to test; a segment at P meets neither side.

  // Proper crossing of segment uv with front segment e sharing no endpoint with it.
  // Touching cases need no test here: a front point on the open segment uv lies
  // in the triangle and is refused above, and no point lies inside a front segment.
  bool crosses(std::uint32_t u, std::uint32_t v, const Segment& e) const {
    if (e.a == u || e.a == v || e.b == u || e.b == v) return false;
    const Vec2 &U = pts_[u], &V = pts_[v], &E = pts_[e.a], &F = pts_[e.b];
    // Segments whose boxes are apart do not meet (comparisons of the very
    // coordinates, exact as the orientations are): most near segments end here.
    if (std::max(E.x, F.x) < std::min(U.x, V.x) || std::min(E.x, F.x) > std::max(U.x, V.x) ||
        std::max(E.y, F.y) < std::min(U.y, V.y) || std::min(E.y, F.y) > std::max(U.y, V.y))
      return false;
    const int s1 = orient2d_inline(U, V, E), s2 = orient2d_inline(U, V, F);
    if (s1 * s2 >= 0) return false;
    const int s3 = orient2d_inline(E, F, U), s4 = orient2d_inline(E, F, V);
    return s3 * s4 < 0;
  }

  void step(std::uint32_t a, std::uint32_t b) {
    bool singular = false;
    const std::uint32_t p = apex(a, b, singular);
    if (singular) ++stats_.n_singular;
    add_triangle(a, b, p, !singular);
  }

 public:
  // The walk of walk_triangles() (core/plane_mesher.h), in the problem's indices,
  // before run(): the front is then the loops and constraints, every point
  // available.
  std::vector<std::array<std::uint32_t, 3>> walk(std::array<std::uint32_t, 2> from,
                                                 const std::function<int(std::uint32_t)>& side,
                                                 std::array<std::uint32_t, 2>& to, QueryExtent* extent) {
    extent_ = extent;
    std::vector<std::uint32_t> renamed(pts_.size());
    for (std::uint32_t i = 0; i < pts_.size(); ++i) renamed[original_[i]] = i;
    auto side_of = [&](std::uint32_t v) { return side(original_[v]); };
    std::vector<std::array<std::uint32_t, 3>> out;
    std::uint32_t u = renamed[from[0]], v = renamed[from[1]];
    for (std::size_t steps = 0; steps <= pts_.size(); ++steps) {
      bool singular = false;
      const std::uint32_t p = apex(u, v, singular);
      out.push_back({original_[u], original_[v], original_[p]});
      // The line leaves the triangle (u, v, p) through v -> p or p -> u.
      const bool through_vp = side_of(p) == side_of(u);
      const std::uint32_t x = through_vp ? v : p, y = through_vp ? p : u;
      if (front_.contains(x, y)) {  // a loop segment (or a constraint): the walk ends
        to = {original_[x], original_[y]};
        return out;
      }
      u = y, v = x;  // the triangle beyond: on y -> x
    }
    to = {~std::uint32_t{0}, ~std::uint32_t{0}};
    return {};
  }

 private:
  // The point Algorithm 2 joins to front segment a -> b (its triangle's apex), and
  // whether its class had several points. Throws FrontError where none is acceptable.
  std::uint32_t apex(std::uint32_t a, std::uint32_t b, bool& singular_class) {
    const Vec2 &A = pts_[a], &B = pts_[b];
    const double len = std::sqrt((B.x - A.x) * (B.x - A.x) + (B.y - A.y) * (B.y - A.y));
    const double nx = -(B.y - A.y) / len, ny = (B.x - A.x) / len;  // v axis, to the left
    rejected_.clear();
    // Bound: at most kMaxRadiusGrowths + 1 disks; the complete one ends the step
    // with a triangle or a FrontError. Per disk, each candidate is tried once.
    double r = kInitialRadius * len;
    for (int growth = 0;; ++growth, r *= 2) {
      // Once the disk would exceed the patch, query every point instead: then the
      // candidate set is complete and the minimal point needs no bound (a sliver
      // next to a long constraint can have a circle far larger than the patch).
      const bool complete = !(r <= 2 * diameter_) || growth >= kMaxRadiusGrowths;
      // The disk D_r: radius r, through A and B, center to the left of AB.
      const double v_r = std::sqrt(std::max(0.0, r * r - 0.25 * len * len));
      const Vec2 c = complete ? center_
                              : Vec2{0.5 * (A.x + B.x) + nx * v_r, 0.5 * (A.y + B.y) + ny * v_r};
      const double radius = complete ? diameter_ : r;
      // cand_: every available point left of AB in the disk (Definition 3) not yet
      // refused (a refused point stays in every larger disk: their left parts grow).
      cand_.clear();
      for_each_in_disk(c, radius * (1 + kQueryInflation) + tiny_, [&](std::uint32_t q) {
        if (q != a && q != b && is_available(q) && orient2d_inline(A, B, pts_[q]) > 0 &&
            (rejected_.empty() || std::find(rejected_.begin(), rejected_.end(), q) == rejected_.end()))
          cand_.push_back(q);
      });
      while (!cand_.empty()) {
        bool singular = false;
        const std::size_t i = choose(A, B, singular);
        const std::uint32_t p = cand_[i];
        // Only a class whose circle lies inside D_r is known to be minimal overall.
        if (!complete && !circle_within(A, B, pts_[p], len, v_r)) break;
        if (acceptable(a, b, p)) {
          singular_class = singular;
          return p;
        }
        ++stats_.n_rejected;
        rejected_.push_back(p);
        cand_[i] = cand_.back();
        cand_.pop_back();
      }
      if (complete) throw FrontError(original_[a], original_[b],
                                     "no point of the patch forms an acceptable triangle", front_left());
      ++stats_.n_radius_growths;
    }
  }

  // Algorithm 1: AB leaves the front; AP and PB join it unless they close a
  // segment already there (then both leave).
  // The triangle's half-edges a -> b, b -> p, p -> a are 3 f, 3 f + 1, 3 f + 2; those
  // closing a segment pair with the one behind it, those opening one ride on it
  // (TwinRecorder).
  void add_triangle(std::uint32_t a, std::uint32_t b, std::uint32_t p, bool delaunay) {
    const std::uint32_t h = static_cast<std::uint32_t>(3 * triangles_.size());
    triangles_.push_back({a, b, p});
    twins_.add_triangle();
    std::uint32_t behind = kNoTwin;
    if (front_.erase(a, b, &behind)) twins_.pair(h, behind);
    if (front_.erase(p, a, &behind)) twins_.pair(h + 2, behind);
    else front_.insert(a, p, delaunay, h + 2);
    if (front_.erase(b, p, &behind)) twins_.pair(h + 1, behind);
    else front_.insert(p, b, delaunay, h + 1);
  }

  PlaneGrid grid_;                        // the candidate source, unless index_ is set
  std::unique_ptr<PointIndex2> index_;    // the k-d tree, for points too clumped for the grid
  std::vector<std::uint32_t> original_;   // our order -> the problem's index
  std::vector<Vec2> pts_;                 // the patch's points in grid (or tree) order
  Front front_;
  PlaneStats& stats_;
  const std::atomic<bool>* cancel_;
  PlacedReporter placed_;  // points placed, for progress
  double diameter_ = 0, tiny_ = 0;
  Vec2 center_;
  std::vector<std::array<std::uint32_t, 3>> triangles_;
  std::vector<std::uint32_t> seen_, cand_, rejected_;
  TwinRecorder twins_;  // started by run() when twins are wanted
  QueryExtent* extent_ = nullptr;  // the walk's: where its queries reach
};

}  // namespace

std::vector<std::array<std::uint32_t, 3>> walk_triangles(const PlaneProblem& problem,
                                                         std::array<std::uint32_t, 2> from,
                                                         const std::function<int(std::uint32_t)>& side,
                                                         std::array<std::uint32_t, 2>& to, QueryExtent* extent) {
  PlaneStats stats;
  PlaneMesher mesher(problem, stats, nullptr);
  return mesher.walk(from, side, to, extent);
}

std::vector<std::array<std::uint32_t, 3>> mesh_plane(const PlaneProblem& problem,
                                                     PlaneStats* stats,
                                                     const std::atomic<bool>* cancel,
                                                     std::atomic<std::size_t>* placed,
                                                     std::vector<std::uint32_t>* twins) {
  PlaneStats local;
  PlaneMesher mesher(problem, stats ? *stats : local, cancel, placed);
  return mesher.run(twins);
}

}  // namespace sdmesh::detail
