#include "core/surface_mesher.h"
#include "core/surface_front.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <string>

#include "core/closed_edges.h"
#include "core/edge_map.h"
#include "core/front.h"
#include "core/front_recovery.h"
#include "core/huge_pages.h"
#include "core/loop_normals.h"
#include "core/point_grid.h"
#include "core/surface_checks.h"
#include "core/unfold.h"
#include "core/spatial_index.h"
#include "core/tolerances.h"

namespace sdmesh::detail {
namespace {

constexpr double kFirstReach = 4.0;       // R may grow to this many |AB| before deferring
// After passes without progress the reach grows 4x a pass; from this many |AB| on, a
// stalled front is first filled by the recovery (core/front_recovery.h), and only
// where that fails does R go on growing, up to the patch's size (the paper's rule).
constexpr double kRecoveryReach = 16.0;
// kQueryInflation, kInitialRadius, kMaxRadiusGrowths, kFoldCos, kEdgeMargin:
// core/tolerances.h.
constexpr std::size_t kCandidateLimit = 32;  // refused candidates before a segment waits
constexpr std::uint32_t kNone = ~std::uint32_t{0};
// The grids' cubes, in point spacings: the point grid's (a ball query then reads
// one to four cubes of about kPointsPerCube points each; fewer, bigger cubes cost
// fewer lookups than the points they add) and the front's.
constexpr double kPointCell = 5.0;
constexpr double kFrontCell = 6.0;
// Points in a cube of kPointCell spacings on a surface, on average (17-19 on the
// paper's surfaces); the spacing guessed from the loops is corrected when the grid
// finds several times more or fewer.
constexpr double kPointsPerCube = 18.0;

// What a surface front segment a -> b carries (core/front.h): the normal it sees
// the patch's unmeshed part on its left from (of the triangle behind it, or
// estimated for a loop segment), and that triangle's third corner (kNone on a
// loop).
struct SurfaceExtra {
  Vec3 normal;
  std::uint32_t behind = kNone;
  std::uint32_t half = kNoTwin;  // that triangle's half-edge b -> a (3 f + k), for the twins
};
using SurfaceFront = AdvancingFront<SurfaceExtra, SegmentGrid3>;
using FrontSegment = SurfaceFront::Slot;

class SurfaceMesher {
 public:
  // with_normals false (the walk, on a band of the points): the loop segments get no
  // normal (a zero vector, which folds against nothing); the walk makes its own.
  SurfaceMesher(const SurfaceProblem& problem, SurfaceStats& stats, const std::atomic<bool>* cancel,
                const Layers* layers = nullptr, std::atomic<std::size_t>* placed = nullptr,
                bool with_normals = true)
      : layers_(layers ? std::make_unique<Layers>(*layers) : nullptr),
        input_(&problem.points),
        on_loop_(problem.points.size(), 0),
        closed_(problem.points.size()),
        stats_(stats),
        cancel_(cancel),
        placed_(placed) {
    const std::vector<Vec3>& input = problem.points;
    Vec3 lo = input.empty() ? Vec3{} : input[0], hi = lo;
    for (const Vec3& p : input) {
      lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
      hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
    }
    diameter_ = norm(hi - lo);
    tiny_ = kRadiusUlps *
            std::max({std::abs(lo.x), std::abs(lo.y), std::abs(lo.z), std::abs(hi.x),
                      std::abs(hi.y), std::abs(hi.z), diameter_});
    double loop_length = 0;
    std::size_t n_loop_segments = 0;
    for (const auto& loop : problem.loops) {
      for (std::size_t i = 0; i < loop.size(); ++i) {
        loop_length += norm(input[loop[(i + 1) % loop.size()]] - input[loop[i]]);
        ++n_loop_segments;
      }
    }
    const double mean = n_loop_segments ? loop_length / n_loop_segments : diameter_;
    // Work in the point grid's order: the points of one cube together, the cubes
    // along a Morton curve (queries read neighbouring memory). The k-d tree, built
    // only when needed, is over the input's order; renamed_ maps its answers.
    // The points' spacing: the loops' mean segment, unless the grid built on it
    // holds far more or fewer points a cube than it would at that spacing (loops
    // much coarser or finer than the points between them); then once more with the
    // spacing that count implies (on a surface a cube's points go with its side
    // squared). Only the speed of the queries depends on it, not their answers.
    double spacing = mean;
    auto cell = [&](double side) { return std::max({side, diameter_ * kMinCell, kNoZero}); };
    original_ = grid_.build(input, lo, cell(kPointCell * spacing));
    const double per_cube = static_cast<double>(input.size()) / static_cast<double>(std::max<std::size_t>(grid_.n_cubes(), 1));
    if (input.size() > 64 * kPointsPerCube && (per_cube > 2 * kPointsPerCube || 2 * per_cube < kPointsPerCube)) {
      spacing *= std::sqrt(kPointsPerCube / per_cube);
      original_ = grid_.build(input, lo, cell(kPointCell * spacing));
    }
    assign_huge(pts_, input.size(), Vec3{});
    assign_huge(renamed_, input.size(), std::uint32_t{0});
    for (std::uint32_t i = 0; i < input.size(); ++i) {
      pts_[i] = input[original_[i]];
      renamed_[original_[i]] = i;
    }
    grid_.attach(pts_);
    std::vector<std::vector<std::uint32_t>> loops = problem.loops;
    for (auto& loop : loops)
      for (auto& v : loop) v = renamed_[v];
    for (const auto& loop : loops)
      for (std::uint32_t v : loop) on_loop_[v] = 1;
    loops_ = loops;
    has_interior_ = std::find(on_loop_.begin(), on_loop_.end(), 0) != on_loop_.end();
    for (const auto& loop : loops) {
      for (std::size_t i = 0; i < loop.size(); ++i) {
        const std::uint32_t a = loop[i], b = loop[(i + 1) % loop.size()];
        constraints_.insert(edge_key(std::min(a, b), std::max(a, b)), 1);
      }
    }
    // The front grid: cubes of kFrontCell spacings, so that the box around a new
    // triangle meets one to four of them.
    const double front_cell = cell(kFrontCell * spacing);
    front_.reset(input.size(), SegmentGrid3(pts_, lo, front_cell), 64);
    // Curves embedded in the patch: walls no new edge may cross (tested like the
    // front's segments, in the new triangle's plane) and edges never flipped. The
    // front reaches a wall from one side, takes it as an edge of the triangle built
    // there and runs on along its other side; so no normal has to be guessed for it.
    walls_.reserve(problem.constraints.size());
    wall_grid_ = SegmentGrid3(pts_, lo, front_cell);
    for (const auto& c : problem.constraints) {
      const std::uint32_t a = renamed_[c[0]], b = renamed_[c[1]];
      const std::uint64_t key = edge_key(std::min(a, b), std::max(a, b));
      if (a == b || constraints_.find(key) != EdgeMap::kNone) continue;  // a loop segment already
      constraints_.insert(key, 1);
      wall_grid_.add(static_cast<std::uint32_t>(walls_.size()), a, b);
      walls_.push_back({a, b});
    }
    // The balls of the loop normals from the grid (the tree only for one too big).
    auto within = [this](const Vec3& c, double radius, std::vector<std::uint32_t>& out) {
      if (grid_.wide_radius_query(c, radius, out)) return;
      const std::size_t from = out.size();
      tree().radius_query(c, radius, out);
      for (std::size_t i = from; i < out.size(); ++i) out[i] = renamed_[out[i]];
    };
    const LoopNormalInput normal_input{pts_, on_loop_, has_interior_, layers_.get(), nearest_points(), within};
    for (const auto& loop : loops) {
      const std::vector<Vec3> normals = with_normals ? loop_normals(normal_input, loop) : std::vector<Vec3>(loop.size());
      for (std::size_t i = 0; i < loop.size(); ++i) insert(loop[i], loop[(i + 1) % loop.size()], normals[i]);
    }
  }

  // The whole patch in the projection onto its best-fit plane (Algorithm 2 there,
  // every point used, the loops kept), then the repair pass: for a patch on which
  // the front failed (docs/algorithm3.md, Recovery). Empty why on success.
  // With unfolded (the input's points mapped into the plane, see unfold()), that
  // map instead of the projection.
  std::vector<std::array<std::uint32_t, 3>> run_projected(std::string& why,
                                                          const std::vector<Vec2>* unfolded = nullptr) {
    StalledFront whole;
    for (const auto& loop : loops_)
      for (std::size_t i = 0; i < loop.size(); ++i) whole.segments.push_back({loop[i], loop[(i + 1) % loop.size()]});
    whole.normals.assign(whole.segments.size(), Vec3{});
    whole.constraints = walls_;
    for (std::uint32_t v = 0; v < pts_.size(); ++v)
      if (!on_loop_[v]) whole.unreached.push_back(v);
    FrontFill fill;
    std::vector<Vec2> map;  // the unfolding in our order
    if (unfolded) {
      map.resize(pts_.size());
      for (std::uint32_t v = 0; v < pts_.size(); ++v) map[v] = (*unfolded)[original_[v]];
      fill = fill_mapped(map, whole);
    } else {
      fill = fill_stalled_front(pts_, whole, /*whole_patch=*/true);
    }
    if (!fill.failure.empty()) {
      why = fill.failure;
      return {};
    }
    triangles_.clear();
    adopt(fill);
    stats_.n_flips = repair_by_flips();
    if (unfolded) {
      std::size_t left = 0;
      stats_.n_flips += mend_folds(pts_, map, constraints_, triangles_, left);
      if (left > 0) why = "through the unfolding, " + std::to_string(left) + " edges fold over 150 degrees";
    }
    for (auto& t : triangles_)
      for (auto& v : t) v = original_[v];
    return std::move(triangles_);
  }

  // twins (may be null): the front's adjacency as mesh_plane() gives it (per
  // half-edge 3 f + k its twin, or kNoTwin where the front did not pair it: the
  // loops, the recovery's regions), left empty where the triangles changed after
  // the front made them (a refill, a flip) or its invariants broke.
  std::vector<std::array<std::uint32_t, 3>> run(std::vector<std::uint32_t>* twins = nullptr) {
    const std::size_t max_triangles = 2 * pts_.size() + 2;
    triangles_.reserve(max_triangles);
    advise_huge_pages(triangles_.data(), max_triangles * sizeof(triangles_[0]));
    if (twins) twins_.start(max_triangles);
    // Work bound: a front step either makes a triangle (fewer than 2n + 2 of them)
    // or defers a segment; a cloud that keeps the front from closing (far from any
    // surface) ends here instead of spinning.
    const std::size_t max_steps = 4 * pts_.size() + 10000;
    double reach = kFirstReach;
    std::size_t made_at_last_pass = 0;
    for (;;) {
      std::uint64_t key;
      if (front_.pop(key)) {
        if ((stats_.n_steps & 255) == 255) {
          if (cancel_ && cancel_->load(std::memory_order_relaxed)) throw CancelledError();
          report_placed();
        }
        if (++stats_.n_steps > max_steps) {
          std::string why;
          if (recover(why)) break;
          const FrontSegment& s = front_[front_.find(key)];
          throw FrontError(original_[s.a], original_[s.b],
                           "work bound reached (" + std::to_string(max_steps) +
                               " front steps): the points do not look like a surface here; recovery: " + why,
                           front_left());
        }
        const std::uint32_t slot = front_.find(key);
        if (!step(slot, reach)) {
          ++stats_.n_deferred;
          deferred_.push_back(key);
        }
        if (triangles_.size() > max_triangles)
          throw FrontError(original_[front_[slot].a], original_[front_[slot].b],
                           "more triangles than a triangulation of the points can have", front_left());
        continue;
      }
      // Keep only deferred segments still on the front.
      std::size_t k = 0;
      for (std::uint64_t d : deferred_)
        if (front_.find(d) != kNone) deferred_[k++] = d;
      deferred_.resize(k);
      if (deferred_.empty()) break;
      // A pass without a new triangle widens the reach; past the whole patch, the
      // front cannot close.
      if (triangles_.size() == made_at_last_pass) {
        const bool can_grow = reach * min_deferred_length() <= 4 * diameter_;
        if (reach >= kRecoveryReach || !can_grow) {
          std::string why;
          if (recover(why)) break;
          if (!can_grow) {
            const FrontSegment& s = front_[front_.find(deferred_.front())];
            throw FrontError(original_[s.a], original_[s.b],
                             "no point forms an acceptable triangle with this segment, and the "
                             "recovery could not fill what is left: " + why,
                             front_left());
          }
          // The recovery could not help: the paper's R, grown at once to the whole
          // patch for one more pass (a bounded number of passes however short the
          // shortest segment; 1e-319 once took hundreds).
          reach = std::max(reach * 4, 4 * diameter_ / min_deferred_length());
        } else {
          reach *= 4;
        }
        ++stats_.n_reach_growths;
      }
      made_at_last_pass = triangles_.size();
      front_.stack(0).insert(front_.stack(0).end(), deferred_.rbegin(), deferred_.rend());
      deferred_.clear();
    }
    report_placed();
    const bool refilled = refill_lost_points();
    stats_.n_flips = repair_by_flips();
    for (auto& t : triangles_)
      for (auto& v : t) v = original_[v];
    if (twins) twins_.hand_over(*twins, !refilled && stats_.n_flips == 0 && front_.n_replaced() == 0, triangles_.size());
    return std::move(triangles_);
  }

 private:
  // The points the front met since the last report, to the caller's counter.
  void report_placed() { placed_.report(front_.n_met()); }

  // What we add where the front stalls (docs/algorithm3.md, Recovery): what is left
  // of the front and the points it never reached are filled region by region by
  // Algorithm 2 in a best-fit plane (core/front_recovery.h). All or nothing: on
  // success the front is done (its triangles join the mesh, their edges go to the
  // repair pass), else why says why and nothing changed.
  bool recover(std::string& why) {
    StalledFront front;
    for (std::uint32_t v = 0; v < pts_.size(); ++v) {
      if (!front_.ever(v)) front.unreached.push_back(v);
      front_.for_each_at(v, [&](std::uint32_t slot) {
        const FrontSegment& s = front_[slot];
        if (s.a == v) {
          front.segments.push_back({s.a, s.b});
          front.normals.push_back(s.normal);
        }
      });
    }
    // The walls the front has not reached (on neither side a triangle).
    for (const auto& w : walls_)
      if (!is_closed(w[0], w[1]) && !front_contains(w[0], w[1]) && !front_contains(w[1], w[0]))
        front.constraints.push_back(w);
    FrontFill fill = fill_stalled_front(pts_, front);
    if (!fill.failure.empty()) {
      why = fill.failure;
      return false;
    }
    adopt(fill);
    return true;
  }

  // Appends a fill's triangles, counts it, and hands every edge of it to the
  // repair pass (a Delaunay fill in a plane need not be semi-Delaunay in space).
  void adopt(const FrontFill& fill) {
    stats_.n_recovered_regions += fill.n_regions;
    stats_.n_recovered_points += fill.n_points;
    for (const auto& t : fill.triangles) {
      triangles_.push_back(t);
      twins_.add_triangle();
      for (int k = 0; k < 3; ++k)
        suspects_.push_back(edge_key(std::min(t[k], t[(k + 1) % 3]), std::max(t[k], t[(k + 1) % 3])));
    }
  }

  // What we add where the front closed over a point it never reached (noise can put
  // a point just outside every band test): refill_lost_points(), core/front_recovery.h.
  // Nothing changes when the fill fails (the caller then sees the lost point).
  // Returns whether it tried (the triangles may then have changed).
  bool refill_lost_points() {
    std::vector<std::uint32_t> lost;
    for (std::uint32_t v = 0; v < pts_.size(); ++v)
      if (!front_.ever(v)) lost.push_back(v);
    if (lost.empty()) return false;
    std::vector<std::uint8_t> meshed(pts_.size());
    for (std::uint32_t v = 0; v < pts_.size(); ++v) meshed[v] = front_.ever(v);
    const FrontFill fill = detail::refill_lost_points(pts_, lost, meshed, nearest_points(), walls_, triangles_);
    if (!fill.failure.empty()) return true;
    adopt(fill);
    for (std::uint32_t q : lost) front_.mark(q);
    return true;
  }

  // The repair pass after the front closes (repair_by_flips(), core/surface_checks.h)
  // on the edges that broke Definition 4 d) when they closed. Returns the flips.
  std::size_t repair_by_flips() {
    if (suspects_.empty()) return 0;  // the common case: nothing to mend, no work
    stats_.n_suspects += suspects_.size();
    std::vector<std::uint64_t> suspects;
    suspects.swap(suspects_);
    return detail::repair_by_flips(pts_, constraints_, tree_rank(), std::move(suspects), triangles_);
  }

  // What is left of the front, in the problem's indices (for --debug-front).
  std::vector<std::array<std::uint32_t, 2>> front_left() const {
    std::vector<std::array<std::uint32_t, 2>> out;
    for (std::uint32_t leaf : tree().leaf_order()) {
      const std::uint32_t v = renamed_[leaf];
      front_.for_each_at(v, [&](std::uint32_t slot) {
        if (front_[slot].a == v) out.push_back({original_[v], original_[front_[slot].b]});
      });
    }
    return out;
  }

  bool available(std::uint32_t v) const { return front_.available(v); }

  // The k-d tree over the input's points, built on first use: for the balls too big
  // for the point grid, the nearest points where the grid finds ties, and the
  // order the repair pass and --debug-front follow.
  const PointIndex3& tree() const {
    if (!tree_) tree_ = std::make_unique<PointIndex3>(*input_);
    return *tree_;
  }

  // The k-d tree's k nearest points, nearest first, in our order: from the point
  // grid when it is sure to give the same list, else from the tree.
  template <class Ignored>
  void nearest(const Vec3& centre, std::size_t k, std::vector<std::uint32_t>& out, Ignored&& ignored) const {
    // Once a tie has built the tree, it answers (no second try on the grid).
    if (!tree_ && grid_.nearest(centre, k, out, ignored)) return;
    tree().nearest(centre, k, out);
    for (auto& q : out) q = renamed_[q];
  }

  // nearest() as a NearestPoints, for the cold parts outside this class.
  NearestPoints nearest_points() const {
    return [this](const Vec3& centre, std::size_t k, std::vector<std::uint32_t>& out,
                  const std::function<bool(std::uint32_t)>& ignored) { nearest(centre, k, out, ignored); };
  }

  // Appends the points closer than radius to centre: from the point grid, or for a
  // ball too big for it from the k-d tree (the same floating-point test).
  void radius_query(const Vec3& centre, double radius, std::vector<std::uint32_t>& out) {
    if (extent_) extent_->add(extent_->axis == 0 ? centre.x : extent_->axis == 1 ? centre.y : centre.z, radius);
    if (grid_.radius_query(centre, radius, out)) return;
    const std::size_t from = out.size();
    tree().radius_query(centre, radius, out);
    for (std::size_t i = from; i < out.size(); ++i) out[i] = renamed_[out[i]];
  }

  // Per point, its place in the k-d tree's leaf order: the order the mesher once
  // numbered its points in, which the repair pass's edge order still follows.
  std::vector<std::uint32_t> tree_rank() const {
    const std::vector<std::uint32_t> leaf = tree().leaf_order();
    std::vector<std::uint32_t> rank(leaf.size());
    for (std::uint32_t i = 0; i < leaf.size(); ++i) rank[renamed_[leaf[i]]] = i;
    return rank;
  }

  // half: the half-edge b -> a of the triangle behind (kNoTwin on a loop).
  void insert(std::uint32_t a, std::uint32_t b, const Vec3& normal, std::uint32_t behind = kNone,
              std::uint32_t half = kNoTwin) {
    front_.insert(a, b, SurfaceExtra{normal, behind, half});
  }

  void erase(std::uint32_t a, std::uint32_t b) {
    closed_.insert(a, b);
    front_.erase(a, b);
  }

  double min_deferred_length() const {
    double m = std::numeric_limits<double>::infinity();
    for (std::uint64_t d : deferred_) {
      const FrontSegment& s = front_[front_.find(d)];
      m = std::min(m, norm(pts_[s.b] - pts_[s.a]));
    }
    return m;
  }

  // Whether edge ab has left the front (it has all the triangles it will get). Only
  // an edge between two points that were both on the front can have.
  bool is_closed(std::uint32_t a, std::uint32_t b) const {
    return front_.ever(a) && front_.ever(b) && closed_.contains(a, b);
  }

  // Algorithm 3, steps 3-8 for one segment; false when it must wait (deferred).
  bool step(std::uint32_t slot, double reach) {
    const FrontSegment s = front_[slot];
    bool singular = false;
    const std::uint32_t p = apex(s.a, s.b, s.normal, reach, singular);
    if (p == kNone) return false;
    if (singular) ++stats_.n_singular;
    add_triangle(s.a, s.b, p);
    return true;
  }

 public:
  // The walk of walk_surface_triangles() (core/surface_front.h), in the problem's
  // indices, before run(): the front is then the loops, every point available.
  // Each edge after the first carries the normal of the triangle before it, as
  // the front's segments do.
  std::vector<std::array<std::uint32_t, 3>> walk(std::array<std::uint32_t, 2> from,
                                                 const std::function<int(std::uint32_t)>& side,
                                                 std::array<std::uint32_t, 2>& to, QueryExtent* extent) {
    extent_ = extent;
    auto side_of = [&](std::uint32_t v) { return side(original_[v]); };
    std::vector<std::array<std::uint32_t, 3>> out;
    std::uint32_t u = renamed_[from[0]], v = renamed_[from[1]];
    to = {kNone, kNone};
    if (!front_contains(u, v)) return {};
    // The first normal by the paper's rule (Fig. 6b): AB x AQ, Q the nearest point
    // off the loops (here, where the band's points are the patch's near the cut).
    // (nearest() lists the points it does not count too: the first it counts is Q.)
    std::vector<std::uint32_t> near;
    nearest(0.5 * (pts_[u] + pts_[v]), 32, near, [&](std::uint32_t w) { return on_loop_[w] != 0; });
    const auto q = std::find_if(near.begin(), near.end(), [&](std::uint32_t w) { return on_loop_[w] == 0; });
    if (q == near.end()) return {};
    if (extent_) {
      const Vec3 m = 0.5 * (pts_[u] + pts_[v]);
      extent_->add(extent_->axis == 0 ? m.x : extent_->axis == 1 ? m.y : m.z, norm(pts_[*q] - m));
    }
    Vec3 normal = normalized(cross(pts_[v] - pts_[u], pts_[*q] - pts_[u]));
    if (!(norm(normal) > 0)) return {};
    for (std::size_t steps = 0; steps <= pts_.size(); ++steps) {
      bool singular = false;
      const std::uint32_t p = apex(u, v, normal, kFirstReach, singular);
      if (p == kNone) return {};
      out.push_back({original_[u], original_[v], original_[p]});
      normal = normalized(cross(pts_[v] - pts_[u], pts_[p] - pts_[u]));
      const bool through_vp = side_of(p) == side_of(u);
      const std::uint32_t x = through_vp ? v : p, y = through_vp ? p : u;
      if (front_contains(x, y)) {  // a loop segment: the walk ends
        to = {original_[x], original_[y]};
        return out;
      }
      u = y, v = x;  // the triangle beyond: on y -> x
    }
    return {};
  }

 private:
  // The point Algorithm 3 joins to a -> b, whose triangle behind has this normal,
  // within reach * |AB|; kNone when the segment must wait. singular_class: whether
  // the minimal class had several points.
  std::uint32_t apex(std::uint32_t a, std::uint32_t b, const Vec3& behind, double reach, bool& singular_class) {
    const Vec3 &A = pts_[a], &B = pts_[b];
    const double len = norm(B - A);
    // Two points so close that |AB| underflows (1e-319 apart) give no frame and no
    // ball: the segment waits, and the recovery or the error takes it.
    if (!(len > 0)) return kNone;
    const Vec3 u1 = (1.0 / len) * (B - A);
    // The frame (17): u1 along AB, u3 the normal made perpendicular to AB, u2 = u3 x u1
    // pointing forward (condition 14).
    const Vec3 u3 = normalized(behind - dot(behind, u1) * u1);
    const Vec3 u2 = cross(u3, u1);
    const Vec3 O = 0.5 * (A + B);
    rejected_.clear();
    // R doubles from 0.8 |AB|; after kMaxRadiusGrowths doublings (a segment far
    // shorter than the patch) it goes to its largest value at once.
    int doublings = 0;
    for (double r = kInitialRadius * len;;
         r = ++doublings < kMaxRadiusGrowths ? 2 * r : std::max(2 * r, std::min(reach * len, 2 * diameter_ + len))) {
      // On a surface the ball stays local (a far point is never the right one), so
      // R stops at reach * |AB| and at the patch's size: the segment waits instead.
      if (r > reach * len || r > 2 * diameter_ + len) return kNone;
      const double t_r = std::sqrt(std::max(0.0, r * r - 0.25 * len * len));
      const Vec3 c = O + t_r * u2;
      seen_.clear();
      radius_query(c, r * (1 + kQueryInflation) + tiny_, seen_);
      std::size_t k = 0;
      for (std::uint32_t q : seen_)
        if (q != a && q != b && available(q) && dot(pts_[q] - O, u2) > 0) seen_[k++] = q;
      seen_.resize(k);
      cand_.clear();
      for (std::uint32_t q : seen_)
        if (std::find(rejected_.begin(), rejected_.end(), q) == rejected_.end()) cand_.push_back(q);
      while (!cand_.empty()) {
        // Theorem 6: the ball centre's u2 coordinate orders the candidates; the
        // singular case takes the largest u2, then the smallest u3, then the index.
        std::size_t best = 0;
        double best_t = 0, best_u2 = 0, best_u3 = 0;
        bool singular = false;
        for (std::size_t i = 0; i < cand_.size(); ++i) {
          const Vec3 d = pts_[cand_[i]] - O;
          const double p2 = dot(d, u2), p3 = dot(d, u3);
          const double t = (dot(d, d) - 0.25 * len * len) / (2 * p2);
          const bool better =
              i == 0 || t < best_t ||
              (t == best_t && (p2 > best_u2 || (p2 == best_u2 && (p3 < best_u3 ||
                                                                  (p3 == best_u3 && original_[cand_[i]] < original_[cand_[best]])))));
          if (i > 0 && t == best_t) singular = true;
          if (i > 0 && t < best_t) singular = false;
          if (better) best = i, best_t = t, best_u2 = p2, best_u3 = p3;
        }
        const std::uint32_t p = cand_[best];
        if (best_t > t_r) break;  // the class may not be minimal overall
        // The front update will write p's lists: start fetching them now.
        front_.prefetch(p);
        closed_.prefetch(p);
        if (acceptable(a, b, p, u3)) {
          singular_class = singular;
          return p;
        }
        ++stats_.n_rejected;
        rejected_.push_back(p);
        if (rejected_.size() >= kCandidateLimit) return kNone;
        cand_[best] = cand_.back();
        cand_.pop_back();
      }
      // Bounded work per step: a segment whose best kCandidateLimit points all fail
      // waits for its neighbours to move.
      if (rejected_.size() >= kCandidateLimit) return kNone;
      ++stats_.n_radius_growths;
    }
  }

  // Step 8 and what a robust mesher adds: the triangle must not fold back against
  // the one behind AB, must keep every edge manifold and consistently oriented, and
  // must not overlap the meshed part (the strips of Fig. 8b, tested as crossings in
  // the new triangle's plane against the front segments near it).
  bool acceptable(std::uint32_t a, std::uint32_t b, std::uint32_t p, const Vec3& behind_normal) {
    const Vec3 &A = pts_[a], &B = pts_[b], &P = pts_[p];
    const Vec3 n = cross(B - A, P - A);
    const double n_len = norm(n);
    if (!(n_len > 0) || dot(n, behind_normal) <= 0) return false;
    if (layers_ && !layers_->allows(A, B, P)) return false;
    // On a folded patch the other layer, away from the fold, is not in the way.
    const int side = layers_ ? layers_->side(A, B, P) : 0;
    auto hidden = [&](const Vec3& q) { return side != 0 && layers_->hidden(q, side); };
    // Edges: P->A closes a front segment P->A or is new (never used, not on the front
    // the other way); likewise B->P.
    const std::uint32_t pa = front_.find(p, a), bp = front_.find(b, p);
    if (pa == kNone && (front_contains(a, p) || is_closed(a, p))) return false;
    if (bp == kNone && (front_contains(p, b) || is_closed(b, p))) return false;
    // Nor a fold (the certificate's: normals over 150 degrees apart) across an edge
    // it closes: the triangle behind P->A (or B->P) and the new one.
    if (pa != kNone && normals_fold(n, front_[pa].normal)) return false;
    if (bp != kNone && normals_fold(n, front_[bp].normal)) return false;

    const Vec3 nz = (1.0 / n_len) * n;
    const Vec3 ex = normalized(B - A);
    const Vec3 ey = cross(nz, ex);
    const double size = std::max({norm(B - A), norm(P - A), norm(P - B)});
    const double band = 0.5 * size;
    auto flat = [&](const Vec3& q) { return Vec2{dot(q - A, ex), dot(q - A, ey)}; };
    auto near_plane = [&](const Vec3& q) { return std::abs(dot(q - A, nz)) < band; };
    const Vec2 a2{0, 0}, b2 = flat(B), p2 = flat(P);
    // A point outside the triangle's box is outside the triangle (the orientations
    // below are exact on these very coordinates).
    // A point within kEdgeMargin * size of an edge counts as on it: the projection
    // into the plane rounds, and a loop point exactly on the edge (three collinear
    // loop points) must not be read as just outside.
    const double margin = kEdgeMargin * size;
    const double x_lo = std::min({0.0, b2.x, p2.x}) - margin, x_hi = std::max({0.0, b2.x, p2.x}) + margin;
    const double y_lo = std::min({0.0, b2.y, p2.y}) - margin, y_hi = std::max({0.0, b2.y, p2.y}) + margin;
    // Left of uv, or within margin of it: c >= -margin |uv|, squared (no root).
    auto left_or_on = [&](const Vec2& u, const Vec2& v, const Vec2& q) {
      const double dx = v.x - u.x, dy = v.y - u.y;
      const double c = dx * (q.y - u.y) - dy * (q.x - u.x);
      return c >= 0 || c * c <= margin * margin * (dx * dx + dy * dy) || orient2d_inline(u, v, q) >= 0;
    };
    // No available point in the closed triangle (other than its corners). The
    // height across AB first: most points of the ball lie outside that band.
    for (std::uint32_t q : seen_) {
      const Vec3 d = pts_[q] - A;
      const double qy = dot(d, ey);
      if (qy < y_lo || qy > y_hi || q == p || !(std::abs(dot(d, nz)) < band) || hidden(pts_[q])) continue;
      const Vec2 q2{dot(d, ex), qy};
      if (q2.x < x_lo || q2.x > x_hi) continue;
      if (left_or_on(a2, b2, q2) && left_or_on(b2, p2, q2) && left_or_on(p2, a2, q2)) return false;
    }
    // No front segment near the triangle crossing AP or BP: those registered in the
    // grid cubes that the triangle's box, widened by the band, meets.
    const Vec3 lo{std::min({A.x, B.x, P.x}) - band, std::min({A.y, B.y, P.y}) - band,
                  std::min({A.z, B.z, P.z}) - band};
    const Vec3 hi{std::max({A.x, B.x, P.x}) + band, std::max({A.y, B.y, P.y}) + band,
                  std::max({A.z, B.z, P.z}) + band};
    // (A box that meets more cubes than there are segment slots, a big ball late in
    // a stalled patch, tests every segment on the front instead.)
    bool crossing = false;
    front_.for_each_near(lo, hi, [&](std::uint32_t slot) {
      const FrontSegment& e = front_[slot];
      // A segment at P, or AB itself, shares an end with both AP and BP, so neither
      // crosses it (crosses()): no projection (two of the seven or so near).
      if (e.a == p || e.b == p || ((e.a == a || e.a == b) && (e.b == a || e.b == b))) return false;
      if (!near_plane(pts_[e.a]) && !near_plane(pts_[e.b])) return false;
      if (hidden(pts_[e.a]) && hidden(pts_[e.b])) return false;
      const Vec2 e2 = flat(pts_[e.a]), f2 = flat(pts_[e.b]);
      crossing = crosses(a, p, e.a, e.b, a2, p2, e2, f2) || crosses(b, p, e.a, e.b, b2, p2, e2, f2);
      return crossing;
    });
    if (crossing || walls_.empty()) return !crossing;
    // Nor an embedded curve's segment (a wall), tested the same way.
    auto wall_crossed = [&](std::uint32_t w) {
      const std::array<std::uint32_t, 2>& e = walls_[w];
      if (!near_plane(pts_[e[0]]) && !near_plane(pts_[e[1]])) return false;
      if (hidden(pts_[e[0]]) && hidden(pts_[e[1]])) return false;
      const Vec2 e2 = flat(pts_[e[0]]), f2 = flat(pts_[e[1]]);
      crossing = crosses(a, p, e[0], e[1], a2, p2, e2, f2) || crosses(b, p, e[0], e[1], b2, p2, e2, f2) ||
                 crosses(a, b, e[0], e[1], a2, b2, e2, f2);
      return crossing;
    };
    if (!wall_grid_.for_each_candidate(lo, hi, walls_.size(), wall_crossed))
      for (std::uint32_t w = 0; w < walls_.size() && !crossing; ++w) wall_crossed(w);
    return !crossing;
  }

  static bool crosses(std::uint32_t u, std::uint32_t v, std::uint32_t ea, std::uint32_t eb, const Vec2& U,
                      const Vec2& V, const Vec2& E, const Vec2& F) {
    if (ea == u || ea == v || eb == u || eb == v) return false;
    // Segments whose boxes are apart do not meet (exact, as the orientations are).
    if (std::max(E.x, F.x) < std::min(U.x, V.x) || std::min(E.x, F.x) > std::max(U.x, V.x) ||
        std::max(E.y, F.y) < std::min(U.y, V.y) || std::min(E.y, F.y) > std::max(U.y, V.y))
      return false;
    const int s1 = orient2d_inline(U, V, E), s2 = orient2d_inline(U, V, F);
    if (s1 * s2 > 0) return false;
    const int s3 = orient2d_inline(E, F, U), s4 = orient2d_inline(E, F, V);
    return s3 * s4 <= 0 && !(s1 == 0 && s2 == 0);
  }

  bool front_contains(std::uint32_t a, std::uint32_t b) const {
    return front_.find(a, b) != kNone;
  }

  // The new triangle's half-edges a -> b, b -> p, p -> a are 3 f, 3 f + 1, 3 f + 2:
  // with twins wanted, those closing a segment pair with the half-edge behind it,
  // and the segments they open carry them.
  void add_triangle(std::uint32_t a, std::uint32_t b, std::uint32_t p) {
    const std::uint32_t h = static_cast<std::uint32_t>(3 * triangles_.size());
    triangles_.push_back({a, b, p});
    twins_.add_triangle();
    const Vec3 n = normalized(cross(pts_[b] - pts_[a], pts_[p] - pts_[a]));
    // Each edge the new triangle closes now has both its triangles: note it for the
    // repair pass when the pair breaks Definition 4 d).
    auto close = [&](std::uint32_t u, std::uint32_t v, std::uint32_t opposite, std::uint32_t mine) {
      const std::uint32_t slot = front_.find(u, v);
      const std::uint32_t other = front_[slot].behind;
      if (other != kNone && breaks_d(u, v, opposite, other))
        suspects_.push_back(edge_key(std::min(u, v), std::max(u, v)));
      twins_.pair(mine, front_[slot].half);
      erase(u, v);
    };
    close(a, b, p, h);
    front_.mark(p);
    if (front_contains(p, a)) close(p, a, b, h + 2);
    else insert(a, p, n, b, h + 2);
    if (front_contains(b, p)) close(b, p, a, h + 1);
    else insert(p, b, n, a, h + 1);
  }

  // Whether the triangles (u, v, c) and (v, u, d) break Definition 4 d): each one's
  // sphere, centred in its own plane, holds the other's far corner.
  bool breaks_d(std::uint32_t u, std::uint32_t v, std::uint32_t c, std::uint32_t d) const {
    return sphere_holds(pts_[u], pts_[v], pts_[c], pts_[d]) && sphere_holds(pts_[v], pts_[u], pts_[d], pts_[c]);
  }

  std::unique_ptr<Layers> layers_;                // see Layers; null on most patches
  const std::vector<Vec3>* input_;                // the problem's points
  mutable std::unique_ptr<PointIndex3> tree_;    // over *input_, in its order; see tree()
  PointGrid3 grid_;        // over pts_
  std::vector<Vec3> pts_;  // the patch's points in the point grid's order
  std::vector<std::uint32_t> original_;  // our order -> the problem's index
  std::vector<std::uint32_t> renamed_;   // the problem's index -> ours
  std::vector<std::uint8_t> on_loop_;
  std::vector<std::vector<std::uint32_t>> loops_;  // the patch's loops, in our order
  EdgeMap constraints_;                    // loop and embedded segments (never flipped)
  std::vector<std::array<std::uint32_t, 2>> walls_;  // embedded segments, in our order
  SegmentGrid3 wall_grid_;                 // walls_ by index, for acceptable()
  ClosedEdges closed_;                     // edges that left the front
  SurfaceStats& stats_;
  const std::atomic<bool>* cancel_;
  PlacedReporter placed_;  // points placed, for progress
  SurfaceFront front_;                     // the advancing front (core/front.h)
  std::vector<std::uint64_t> deferred_;
  std::vector<std::array<std::uint32_t, 3>> triangles_;
  std::vector<std::uint32_t> seen_, cand_, rejected_;
  std::vector<std::uint64_t> suspects_;  // interior edges that broke Definition 4 d) when closed
  TwinRecorder twins_;                   // started by run() when twins are wanted
  double diameter_ = 0, tiny_ = 0;
  bool has_interior_ = false;
  QueryExtent* extent_ = nullptr;  // the walk's: where its queries reach
};

}  // namespace

std::vector<std::array<std::uint32_t, 3>> walk_surface_triangles(const SurfaceProblem& problem,
                                                                 std::array<std::uint32_t, 2> from,
                                                                 const std::function<int(std::uint32_t)>& side,
                                                                 std::array<std::uint32_t, 2>& to,
                                                                 QueryExtent* extent) {
  SurfaceStats stats;
  SurfaceMesher mesher(problem, stats, nullptr, nullptr, nullptr, /*with_normals=*/false);
  return mesher.walk(from, side, to, extent);
}

std::vector<std::array<std::uint32_t, 3>> run_front(const SurfaceProblem& problem, SurfaceStats& stats,
                                                    const std::atomic<bool>* cancel, const Layers* layers,
                                                    std::atomic<std::size_t>* placed, std::vector<std::uint32_t>* twins) {
  SurfaceMesher mesher(problem, stats, cancel, layers, placed);
  return mesher.run(twins);
}

std::vector<std::array<std::uint32_t, 3>> run_projected(const SurfaceProblem& problem, SurfaceStats& stats,
                                                        const std::atomic<bool>* cancel, std::string& why,
                                                        const std::vector<Vec2>* unfolded) {
  SurfaceMesher mesher(problem, stats, cancel);
  return mesher.run_projected(why, unfolded);
}

}  // namespace sdmesh::detail
