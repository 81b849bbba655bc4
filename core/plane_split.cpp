#include "core/plane_split.h"

#include <algorithm>
#include <cmath>

#include "core/edge_map.h"

namespace sdmesh::detail {
namespace {

constexpr std::uint32_t kNo = ~std::uint32_t{0};

// Twice the signed area of a loop.
double twice_area(const std::vector<Vec2>& P, const std::vector<std::uint32_t>& loop) {
  double a = 0;
  for (std::size_t i = 0; i < loop.size(); ++i) {
    const Vec2 &p = P[loop[i]], &q = P[loop[(i + 1) % loop.size()]];
    a += p.x * q.y - p.y * q.x;
  }
  return a;
}

// The pieces on each side of the corridor; false where a side's segments do not
// chain into simple loops (the corridor touches a loop or itself).
template <class Side>
bool build_pieces(const PlaneProblem& pr, Side side, const std::array<std::uint32_t, 2>& from,
                  const std::array<std::uint32_t, 2>& to, PlaneSplit& out) {
  const std::size_t n = pr.points.size();
  std::vector<char> in_corridor(n, 0), on_loop(n, 0), assigned(n, 0);
  EdgeMap corridor(3 * out.corridor.size() + 16);
  for (const auto& t : out.corridor)
    for (int k = 0; k < 3; ++k) {
      in_corridor[t[k]] = 1;
      corridor.insert(edge_key(t[k], t[(k + 1) % 3]), 1);
    }
  std::array<std::vector<std::array<std::uint32_t, 2>>, 2> segs;
  for (const auto& loop : pr.loops)
    for (std::size_t i = 0; i < loop.size(); ++i) {
      const std::uint32_t a = loop[i], b = loop[(i + 1) % loop.size()];
      on_loop[a] = 1;
      if ((a == from[0] && b == from[1]) || (a == to[0] && b == to[1])) continue;
      if (side(a) != side(b)) return false;
      segs[side(a)].push_back({a, b});
    }
  // The corridor's boundary, run the other way (the pieces lie beyond it).
  for (const auto& t : out.corridor)
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t x = t[k], y = t[(k + 1) % 3];
      if (corridor.find(edge_key(y, x)) != EdgeMap::kNone) continue;
      if ((x == from[0] && y == from[1]) || (x == to[0] && y == to[1])) continue;
      if (side(x) != side(y)) return false;
      segs[side(x)].push_back({y, x});
    }
  for (int s = 0; s < 2; ++s) {
    // A loop segment that is also a corridor edge comes with its reverse: neither
    // bounds the piece.
    EdgeMap directed(2 * segs[s].size() + 16);
    for (const auto& e : segs[s]) directed.insert(edge_key(e[0], e[1]), 1);
    std::vector<std::uint32_t> next(n, kNo);
    std::size_t kept = 0;
    for (const auto& e : segs[s]) {
      if (directed.find(edge_key(e[1], e[0])) != EdgeMap::kNone) continue;
      if (next[e[0]] != kNo) return false;  // two segments leave one point: not simple
      next[e[0]] = e[1];
      ++kept;
    }
    if (kept < 3) return false;
    PlaneProblem& piece = out.pieces[s];
    std::vector<std::uint32_t>& global = out.global[s];
    piece = PlaneProblem{};
    global.clear();
    std::vector<std::uint32_t> local(n, kNo);
    // Loops in the order of their first segment (deterministic).
    std::size_t chained = 0;
    for (const auto& e : segs[s]) {
      const std::uint32_t start = e[0];
      if (next[start] == kNo || local[start] != kNo) continue;
      std::vector<std::uint32_t> loop;
      std::uint32_t v = start;
      do {
        if (local[v] != kNo || next[v] == kNo) return false;  // runs into another loop, or open
        local[v] = static_cast<std::uint32_t>(global.size());
        assigned[v] = 1;
        global.push_back(v);
        loop.push_back(local[v]);
        v = next[v];
      } while (v != start);
      chained += loop.size();
      piece.loops.push_back(std::move(loop));
    }
    if (chained != kept) return false;
    // Interior points: those on this side that the corridor and the loops leave.
    for (std::uint32_t v = 0; v < n; ++v)
      if (!in_corridor[v] && !on_loop[v] && side(v) == s) {
        assigned[v] = 1;
        local[v] = static_cast<std::uint32_t>(global.size());
        global.push_back(v);
      }
    piece.points.reserve(global.size());
    for (std::uint32_t v : global) piece.points.push_back(pr.points[v]);
  }
  // Every point the corridor does not reach is in a piece.
  for (std::uint32_t v = 0; v < n; ++v)
    if (!in_corridor[v] && !assigned[v]) return false;
  return true;
}

}  // namespace

bool split_plane(const PlaneProblem& pr, PlaneSplit& out) {
  const auto& P = pr.points;
  const std::size_t n = P.size();
  if (!pr.constraints.empty() || pr.loops.empty() || n < 16) return false;
  double x0 = P[0].x, x1 = x0, y0 = P[0].y, y1 = y0;
  for (const Vec2& p : P) x0 = std::min(x0, p.x), x1 = std::max(x1, p.x), y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
  const int axis = x1 - x0 >= y1 - y0 ? 0 : 1;
  auto coord = [&](std::uint32_t v) { return axis == 0 ? P[v].x : P[v].y; };
  // The outer loop: the one of largest positive area.
  std::size_t outer = 0;
  double best = -1;
  for (std::size_t l = 0; l < pr.loops.size(); ++l) {
    const double a = twice_area(P, pr.loops[l]);
    if (a > best) best = a, outer = l;
  }
  std::vector<double> values(n);
  for (std::uint32_t v = 0; v < n; ++v) values[v] = coord(v);
  for (double q : {0.5, 0.4, 0.6, 0.3, 0.7}) {
    std::vector<double> sorted = values;
    const std::size_t k = static_cast<std::size_t>(q * static_cast<double>(n - 1));
    std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(k), sorted.end());
    const double c = sorted[k];
    auto side = [&](std::uint32_t v) { return coord(v) < c ? 0 : 1; };
    // The outer loop crossed exactly twice, no hole crossed.
    std::vector<std::array<std::uint32_t, 2>> crossing;
    bool holes_crossed = false;
    for (std::size_t l = 0; l < pr.loops.size(); ++l) {
      const auto& loop = pr.loops[l];
      for (std::size_t i = 0; i < loop.size(); ++i) {
        const std::uint32_t a = loop[i], b = loop[(i + 1) % loop.size()];
        if (side(a) == side(b)) continue;
        if (l == outer) crossing.push_back({a, b});
        else holes_crossed = true;
      }
    }
    if (holes_crossed || crossing.size() != 2) continue;
    std::array<std::uint32_t, 2> to{};
    out.corridor = walk_triangles(pr, crossing[0], side, to);
    if (out.corridor.empty() || to != crossing[1]) continue;
    if (build_pieces(pr, side, crossing[0], crossing[1], out)) return true;
  }
  return false;
}

}  // namespace sdmesh::detail
