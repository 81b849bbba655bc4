#include "core/patch_split.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "core/edge_map.h"
#include "core/surface_checks.h"
#include "core/surface_front.h"

namespace sdmesh::detail {
namespace {

constexpr std::uint32_t kNo = ~std::uint32_t{0};

}  // namespace

// Values are counted in 4096 buckets by a non-decreasing function of the value
// ((v - lo) * scale, rounded down: monotone under rounding), so every value of a
// lower bucket is smaller than every value of a higher one; the bucket that holds
// rank k is collected and the selection runs in it alone. The buckets are found
// once for every rank asked.
Ranks::Ranks(const std::vector<double>& values) : values_(&values), count_(kBuckets, 0) {
  if (values.empty()) return;
  const auto [lo_it, hi_it] = std::minmax_element(values.begin(), values.end());
  const double range = *hi_it - *lo_it;
  lo_ = *lo_it;
  scale_ = static_cast<double>(kBuckets) / range;
  // One bucket where there are no finite ones (equal values, a range that overflows,
  // or one so small that 4096 / range does).
  spread_ = range > 0 && range <= std::numeric_limits<double>::max() && scale_ <= 1e300;
  for (double v : values) ++count_[bucket(v)];
}

// Each value's bucket is computed again where it is asked for (once per rank: the
// cut asks one rank, seldom more), not stored.
std::size_t Ranks::bucket(double value) const {
  return spread_ ? std::min<std::size_t>(kBuckets - 1, static_cast<std::size_t>((value - lo_) * scale_)) : 0;
}

double Ranks::kth_smallest(std::size_t k) const {
  std::size_t b = 0, below = 0;
  while (below + count_[b] <= k) below += count_[b++];
  std::vector<double> in;
  in.reserve(count_[b]);
  for (double v : *values_)
    if (bucket(v) == b) in.push_back(v);
  const auto at = in.begin() + static_cast<std::ptrdiff_t>(k - below);
  std::nth_element(in.begin(), at, in.end());
  return *at;
}

template <class Point>
bool cut_along_corridor(const PatchProblem<Point>& pr, const CutSide& side,
                        const std::array<std::uint32_t, 2>& from, const std::array<std::uint32_t, 2>& to,
                        PatchSplit<Point>& out) {
  const std::size_t n = pr.points.size();
  // Per point: bit 0 its side, bit 1 in the corridor, bit 2 on a loop, bit 3 in a piece.
  enum : char { kSide = 1, kCorridor = 2, kLoop = 4, kAssigned = 8 };
  std::vector<char> mark(n);
  for (std::uint32_t v = 0; v < n; ++v) mark[v] = static_cast<char>(side(v) == 1 ? kSide : 0);
  auto side_of = [&](std::uint32_t v) { return mark[v] & kSide; };
  EdgeMap corridor(3 * out.corridor.size() + 16);
  for (const auto& t : out.corridor)
    for (int k = 0; k < 3; ++k) {
      mark[t[k]] |= kCorridor;
      corridor.insert(edge_key(t[k], t[(k + 1) % 3]), 1);
    }
  std::array<std::vector<std::array<std::uint32_t, 2>>, 2> segs;
  for (const auto& loop : pr.loops)
    for (std::size_t i = 0; i < loop.size(); ++i) {
      const std::uint32_t a = loop[i], b = loop[(i + 1) % loop.size()];
      mark[a] |= kLoop;
      if ((a == from[0] && b == from[1]) || (a == to[0] && b == to[1])) continue;
      if (side_of(a) != side_of(b)) return false;
      segs[side_of(a)].push_back({a, b});
    }
  // The corridor's boundary, run the other way (the pieces lie beyond it).
  for (const auto& t : out.corridor)
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t x = t[k], y = t[(k + 1) % 3];
      if (corridor.find(edge_key(y, x)) != EdgeMap::kNone) continue;
      if ((x == from[0] && y == from[1]) || (x == to[0] && y == to[1])) continue;
      if (side_of(x) != side_of(y)) return false;
      segs[side_of(x)].push_back({y, x});
    }
  for (int s = 0; s < 2; ++s) {
    // A loop segment that is also a corridor edge comes with its reverse: neither
    // bounds the piece.
    EdgeMap directed(2 * segs[s].size() + 16);
    for (const auto& e : segs[s]) directed.insert(edge_key(e[0], e[1]), 1);
    EdgeMap next(segs[s].size() + 16);  // point -> the point after it on its loop
    std::size_t kept = 0;
    for (const auto& e : segs[s]) {
      if (directed.find(edge_key(e[1], e[0])) != EdgeMap::kNone) continue;
      if (next.find(e[0]) != EdgeMap::kNone) return false;  // two segments leave one point: not simple
      next.insert(e[0], e[1]);
      ++kept;
    }
    if (kept < 3) return false;
    PatchProblem<Point>& piece = out.pieces[s];
    std::vector<std::uint32_t>& global = out.global[s];
    piece = PatchProblem<Point>{};
    global.clear();
    EdgeMap local(kept + 16);  // loop point -> its index in the piece
    // Loops in the order of their first segment (deterministic).
    std::size_t chained = 0;
    for (const auto& e : segs[s]) {
      const std::uint32_t start = e[0];
      if (next.find(start) == EdgeMap::kNone || local.find(start) != EdgeMap::kNone) continue;
      std::vector<std::uint32_t> loop;
      std::uint32_t v = start;
      do {
        const std::uint32_t after = next.find(v);
        if (local.find(v) != EdgeMap::kNone || after == EdgeMap::kNone) return false;  // into another loop, or open
        const std::uint32_t index = static_cast<std::uint32_t>(global.size());
        local.insert(v, index);
        mark[v] |= kAssigned;
        global.push_back(v);
        loop.push_back(index);
        v = after;
      } while (v != start);
      chained += loop.size();
      piece.loops.push_back(std::move(loop));
    }
    if (chained != kept) return false;
  }
  // Interior points: those that the corridor and the loops leave, each on its side.
  for (std::uint32_t v = 0; v < n; ++v)
    if (!(mark[v] & (kCorridor | kLoop))) {
      mark[v] |= kAssigned;
      out.global[side_of(v)].push_back(v);
    }
  for (int s = 0; s < 2; ++s) {
    out.pieces[s].points.reserve(out.global[s].size());
    for (std::uint32_t v : out.global[s]) out.pieces[s].points.push_back(pr.points[v]);
  }
  // Every point the corridor does not reach is in a piece.
  for (std::uint32_t v = 0; v < n; ++v)
    if (!(mark[v] & (kCorridor | kAssigned))) return false;
  return true;
}

template <class Point>
std::vector<std::array<std::uint32_t, 2>> cut_crossings(const PatchProblem<Point>& pr, const CutSide& side) {
  std::vector<std::array<std::uint32_t, 2>> crossing;
  int crossed_loops = 0;
  for (const auto& loop : pr.loops) {
    const std::size_t before = crossing.size();
    for (std::size_t i = 0; i < loop.size(); ++i) {
      const std::uint32_t a = loop[i], b = loop[(i + 1) % loop.size()];
      if (side(a) != side(b)) crossing.push_back({a, b});
    }
    crossed_loops += crossing.size() > before;
  }
  if (crossed_loops != 1 || crossing.size() != 2) crossing.clear();
  return crossing;
}

template bool cut_along_corridor<Vec2>(const PatchProblem<Vec2>&, const CutSide&,
                                       const std::array<std::uint32_t, 2>&, const std::array<std::uint32_t, 2>&,
                                       PatchSplit<Vec2>&);
template bool cut_along_corridor<Vec3>(const PatchProblem<Vec3>&, const CutSide&,
                                       const std::array<std::uint32_t, 2>&, const std::array<std::uint32_t, 2>&,
                                       PatchSplit<Vec3>&);
template std::vector<std::array<std::uint32_t, 2>> cut_crossings<Vec2>(const PatchProblem<Vec2>&, const CutSide&);
template std::vector<std::array<std::uint32_t, 2>> cut_crossings<Vec3>(const PatchProblem<Vec3>&, const CutSide&);

namespace {

double coordinate(const Vec2& p, int axis) { return axis == 0 ? p.x : p.y; }
double coordinate(const Vec3& p, int axis) { return axis == 0 ? p.x : axis == 1 ? p.y : p.z; }
int n_axes(const Vec2&) { return 2; }
int n_axes(const Vec3&) { return 3; }

// The cut of split_plane() and split_surface(): a plane (a line in the plane)
// across the patch's longest box side through the median point, else the 40, 60,
// 30 or 70 percent point; walk(from, side, to) finds the corridor.
template <class Point, class Walk>
bool split_patch(const PatchProblem<Point>& pr, PatchSplit<Point>& out, Walk walk) {
  const auto& P = pr.points;
  const std::size_t n = P.size();
  if (!pr.constraints.empty() || pr.loops.empty() || n < 16) return false;
  // The box's sides: the cut goes across the longest; the spacing is the longest
  // over sqrt(n) in the plane, sqrt(area / n) over the two longest on a surface.
  double extent[3] = {0, 0, 0};
  const int axes = n_axes(P[0]);
  for (int k = 0; k < axes; ++k) {
    double lo = coordinate(P[0], k), hi = lo;
    for (const Point& p : P) lo = std::min(lo, coordinate(p, k)), hi = std::max(hi, coordinate(p, k));
    extent[k] = hi - lo;
  }
  const int axis = static_cast<int>(std::max_element(extent, extent + axes) - extent);
  const double widest = extent[axis];
  double sides[3] = {extent[0], extent[1], extent[2]};
  std::sort(sides, sides + 3);
  const double spacing = axes == 2 ? widest / std::sqrt(static_cast<double>(n))
                                   : std::sqrt(sides[1] * sides[2] / static_cast<double>(n));
  std::vector<double> values(n);
  for (std::uint32_t v = 0; v < n; ++v) values[v] = coordinate(P[v], axis);
  std::vector<char> on_loop(n, 0);
  for (const auto& loop : pr.loops)
    for (std::uint32_t v : loop) on_loop[v] = 1;
  // The walk runs on a band of the points: every loop point and the others within
  // w of the cut, w from 8 spacings doubling while the walk's ball queries reach
  // past the band (only then could a point outside it matter).
  std::vector<std::uint32_t> local(n, kNo);
  const Ranks ranks(values);
  for (double q : {0.5, 0.4, 0.6, 0.3, 0.7}) {
    const double c = ranks.kth_smallest(static_cast<std::size_t>(q * static_cast<double>(n - 1)));
    const CutSide side{&values, c};
    // One loop (in the plane the outer one: a line crossing a hole also crosses the
    // outer loop) crossed exactly twice.
    const std::vector<std::array<std::uint32_t, 2>> crossing = cut_crossings(pr, side);
    if (crossing.empty()) continue;
    for (double w = 8 * spacing; w < widest; w *= 2) {
      PatchProblem<Point> band;
      std::vector<std::uint32_t> global;
      auto add = [&](std::uint32_t v) {
        if (local[v] != kNo) return;
        local[v] = static_cast<std::uint32_t>(global.size());
        global.push_back(v);
        band.points.push_back(P[v]);
      };
      for (const auto& loop : pr.loops) {
        band.loops.emplace_back();
        for (std::uint32_t v : loop) {
          add(v);
          band.loops.back().push_back(local[v]);
        }
      }
      for (std::uint32_t v = 0; v < n; ++v)
        if (!on_loop[v] && std::abs(values[v] - c) < w) add(v);
      const std::function<int(std::uint32_t)> band_side = [&](std::uint32_t v) { return side(global[v]); };
      std::array<std::uint32_t, 2> to{};
      QueryExtent reach;
      reach.axis = axis;
      std::vector<std::array<std::uint32_t, 3>> corridor;
      bool inside = true;
      try {
        corridor = walk(band, std::array<std::uint32_t, 2>{local[crossing[0][0]], local[crossing[0][1]]}, band_side,
                        to, &reach);
        inside = reach.lo > c - w && reach.hi < c + w;
      } catch (const FrontError&) {  // no triangle within the band: a wider one
        inside = false;
      }
      const bool ended = !corridor.empty() && to[0] != kNo && global[to[0]] == crossing[1][0] &&
                         global[to[1]] == crossing[1][1];
      for (std::uint32_t v : global) local[v] = kNo;
      if (!inside) continue;  // a wider band
      if (!ended) break;      // the walk failed: the next cut
      for (auto& t : corridor)
        for (auto& v : t) v = global[v];
      out.corridor = std::move(corridor);
      if (cut_along_corridor(pr, side, crossing[0], crossing[1], out)) return true;
      break;
    }
  }
  return false;
}

}  // namespace

bool split_plane(const PlaneProblem& pr, PlaneSplit& out) {
  return split_patch(pr, out, [](const PlaneProblem& band, std::array<std::uint32_t, 2> from,
                                 const std::function<int(std::uint32_t)>& side, std::array<std::uint32_t, 2>& to,
                                 QueryExtent* reach) { return walk_triangles(band, from, side, to, reach); });
}

bool split_surface(const SurfaceProblem& pr, SurfaceSplit& out) {
  return split_patch(pr, out, [](const SurfaceProblem& band, std::array<std::uint32_t, 2> from,
                                 const std::function<int(std::uint32_t)>& side, std::array<std::uint32_t, 2>& to,
                                 QueryExtent* reach) { return walk_surface_triangles(band, from, side, to, reach); });
}

bool repair_joined(const SurfaceProblem& problem, const std::vector<std::array<std::uint32_t, 3>>& corridor,
                   const std::vector<std::vector<std::array<std::uint32_t, 3>>*>& lists, std::size_t& flips,
                   std::vector<FaceAt>* near_faces) {
  const std::size_t n = problem.points.size();
  // ring[v]: 1 for the corridor's points, r + 1 for those r steps of faces away
  // (r <= 2), 0 beyond. Each pass widens by one step: it looks only at the marks
  // set before it.
  std::vector<unsigned char> ring(n, 0);
  for (const auto& t : corridor)
    for (std::uint32_t v : t) ring[v] = 1;
  std::vector<std::uint64_t> suspects;
  suspects.reserve(3 * corridor.size());
  for (const auto& t : corridor)
    for (int c = 0; c < 3; ++c) suspects.push_back(edge_key(std::min(t[c], t[(c + 1) % 3]), std::max(t[c], t[(c + 1) % 3])));
  for (unsigned char r = 1; r <= 2; ++r) {
    auto within = [&](std::uint32_t v) { return ring[v] != 0 && ring[v] <= r; };
    for (const auto* list : lists)
      for (const auto& t : *list)
        if (within(t[0]) || within(t[1]) || within(t[2]))
          for (std::uint32_t v : t)
            if (ring[v] == 0) ring[v] = static_cast<unsigned char>(r + 1);
  }
  std::vector<FaceAt> near;
  std::vector<std::array<std::uint32_t, 3>> local;
  for (std::uint32_t l = 0; l < lists.size(); ++l) {
    const auto& list = *lists[l];
    for (std::uint32_t f = 0; f < list.size(); ++f)
      if (ring[list[f][0]] && ring[list[f][1]] && ring[list[f][2]]) near.push_back({l, f}), local.push_back(list[f]);
  }
  const EdgeMap loop_segments = fixed_edges(problem);  // the loops' (a cut patch has no constraints)
  std::vector<std::uint32_t> rank(n);
  for (std::uint32_t i = 0; i < n; ++i) rank[i] = i;
  flips = repair_by_flips(problem.points, loop_segments, rank, std::move(suspects), local);
  for (std::size_t k = 0; k < near.size(); ++k) (*lists[near[k].list])[near[k].index] = local[k];
  if (near_faces) *near_faces = std::move(near);
  return count_d_violations(problem, local) == 0;
}

bool join_surface_pieces(const SurfaceProblem& problem, const SurfaceSplit& split,
                         std::array<std::vector<std::array<std::uint32_t, 3>>, 2> pieces,
                         std::vector<std::array<std::uint32_t, 3>>& out, std::size_t& flips) {
  out = join_pieces(split, std::move(pieces));
  return repair_joined(problem, split.corridor, {&out}, flips);
}

}  // namespace sdmesh::detail
