// The projection that proves a mesh meets itself nowhere (check/projection_certificate.h).
#include "check/projection_certificate.h"

#include "check/self_intersection.h"

#include <algorithm>
#include <cmath>

namespace sdmesh::detail {
namespace {

/// Edges u -> v and v -> w overlap beyond v: w - v and u - v point the same way
/// (exact: a sign, then comparisons).
bool fold_back(const Vec2& u, const Vec2& v, const Vec2& w) {
  if (orient2d_inline(u, v, w) != 0) return false;
  auto sign = [](double a, double b) { return (a > b) - (a < b); };
  return sign(u.x, v.x) == sign(w.x, v.x) && sign(u.y, v.y) == sign(w.y, v.y);
}

}  // namespace

AxisProjection dominant_projection(const Vec3* P, const std::vector<std::array<std::uint32_t, 3>>& tris) {
  const std::size_t step = std::max<std::size_t>(1, tris.size() / 4096);
  Vec3 sum;
  for (std::size_t t = 0; t < tris.size(); t += step) {
    const Vec3 &a = P[tris[t][0]], &b = P[tris[t][1]], &c = P[tris[t][2]];
    sum = sum + cross(b - a, c - a);
  }
  const double m[3] = {std::fabs(sum.x), std::fabs(sum.y), std::fabs(sum.z)};
  if (m[0] > m[1] && m[0] > m[2]) return {1, 2};
  if (m[1] > m[2]) return {2, 0};
  return {0, 1};
}

bool free_curves_bound_once(const std::vector<std::array<std::uint32_t, 2>>& edges_in, const Vec3* P,
                            const AxisProjection& proj) {
  const std::size_t n = edges_in.size();
  if (n == 0) return true;
  if (n < 3) return false;
  // Edges by their first vertex; each vertex must start one and end one.
  std::vector<std::array<std::uint32_t, 2>> edges = edges_in;
  std::sort(edges.begin(), edges.end());
  for (std::size_t i = 1; i < n; ++i)
    if (edges[i][0] == edges[i - 1][0]) return false;
  std::vector<std::uint32_t> ends(n);
  for (std::size_t i = 0; i < n; ++i) ends[i] = edges[i][1];
  std::sort(ends.begin(), ends.end());
  for (std::size_t i = 0; i < n; ++i)
    if (ends[i] != edges[i][0]) return false;  // the same sets, each vertex once
  auto index_from = [&edges](std::uint32_t v) {
    return static_cast<std::size_t>(
        std::lower_bound(edges.begin(), edges.end(), std::array<std::uint32_t, 2>{v, 0}) - edges.begin());
  };
  std::vector<std::uint32_t> next(n), curve(n, UINT32_MAX);
  for (std::size_t i = 0; i < n; ++i) next[i] = static_cast<std::uint32_t>(index_from(edges[i][1]));
  std::vector<std::size_t> curve_start;  // an edge of each curve
  for (std::size_t i = 0; i < n; ++i) {
    if (curve[i] != UINT32_MAX) continue;
    if (curve_start.size() == 256) return false;
    const auto c = static_cast<std::uint32_t>(curve_start.size());
    curve_start.push_back(i);
    for (std::size_t k = i; curve[k] == UINT32_MAX; k = next[k]) curve[k] = c;
  }

  // Every pair of edges that do not follow each other, through a uniform grid of
  // about n cells over the curves' box: their closed segments must not meet.
  std::vector<Vec2> from(n), to(n);
  double x0 = INFINITY, y0 = INFINITY, x1 = -INFINITY, y1 = -INFINITY;
  for (std::size_t i = 0; i < n; ++i) {
    from[i] = proj(P[edges[i][0]]);
    to[i] = proj(P[edges[i][1]]);
    x0 = std::min(x0, from[i].x);
    x1 = std::max(x1, from[i].x);
    y0 = std::min(y0, from[i].y);
    y1 = std::max(y1, from[i].y);
  }
  if (!(x1 > x0) || !(y1 > y0) || !std::isfinite(x1 - x0) || !std::isfinite(y1 - y0)) return false;
  const auto g = static_cast<std::size_t>(std::ceil(std::sqrt(static_cast<double>(n))));
  const double sx = static_cast<double>(g) / (x1 - x0), sy = static_cast<double>(g) / (y1 - y0);
  auto cell = [g](double c, double c0, double s) {
    const double k = std::floor((c - c0) * s);
    return k < 0 ? std::size_t{0} : std::min(g - 1, static_cast<std::size_t>(k));
  };
  std::vector<std::array<std::size_t, 4>> span(n);  // i0, i1, j0, j1
  std::vector<std::size_t> count(g * g + 1, 0);
  std::size_t entries = 0;
  for (std::size_t e = 0; e < n; ++e) {
    span[e] = {cell(std::min(from[e].x, to[e].x), x0, sx), cell(std::max(from[e].x, to[e].x), x0, sx),
               cell(std::min(from[e].y, to[e].y), y0, sy), cell(std::max(from[e].y, to[e].y), y0, sy)};
    entries += (span[e][1] - span[e][0] + 1) * (span[e][3] - span[e][2] + 1);
    if (entries > 8 * n + 64) return false;
    for (std::size_t j = span[e][2]; j <= span[e][3]; ++j)
      for (std::size_t i = span[e][0]; i <= span[e][1]; ++i) ++count[j * g + i + 1];
  }
  for (std::size_t c = 1; c < count.size(); ++c) count[c] += count[c - 1];
  std::vector<std::uint32_t> in_cell(entries);
  {
    std::vector<std::size_t> place(count.begin(), count.end() - 1);
    for (std::size_t e = 0; e < n; ++e)
      for (std::size_t j = span[e][2]; j <= span[e][3]; ++j)
        for (std::size_t i = span[e][0]; i <= span[e][1]; ++i) in_cell[place[j * g + i]++] = static_cast<std::uint32_t>(e);
  }
  std::size_t work = 0;
  for (std::size_t c = 0; c + 1 < count.size(); ++c) {
    const std::size_t b = count[c], e = count[c + 1];
    work += (e - b) * (e - b);
    if (work > 64 * n + 1024) return false;
    for (std::size_t x = b; x < e; ++x) {
      const std::uint32_t s = in_cell[x];
      for (std::size_t y = x + 1; y < e; ++y) {
        const std::uint32_t t = in_cell[y];
        // Edges that follow each other share their middle vertex, and only it.
        if (next[s] == t && fold_back(from[s], to[s], to[t])) return false;
        if (next[t] == s && fold_back(from[t], to[t], to[s])) return false;
        if (next[s] != t && next[t] != s && segments_meet(from[s], to[s], from[t], to[t])) return false;
      }
    }
  }

  // Each curve's turn at its lowest point (least x, then y: its neighbours lie on
  // one side, so the sign is its orientation), and the other curves' winding
  // number there (that point lies on none of them).
  for (std::size_t c = 0; c < curve_start.size(); ++c) {
    std::size_t low = curve_start[c];
    for (std::size_t k = next[low]; k != curve_start[c]; k = next[k])
      if (from[k].x < from[low].x || (from[k].x == from[low].x && from[k].y < from[low].y)) low = k;
    std::size_t before = low;
    while (next[before] != low) before = next[before];
    const int turn = orient2d_inline(from[before], from[low], to[low]);
    if (turn == 0) return false;
    const Vec2 p = from[low];
    long winding = 0;
    for (std::size_t e = 0; e < n; ++e) {
      if (curve[e] == c) continue;
      const Vec2 &a = from[e], &b = to[e];
      if (a.y <= p.y && p.y < b.y && orient2d_inline(a, b, p) > 0) ++winding;
      if (b.y <= p.y && p.y < a.y && orient2d_inline(a, b, p) < 0) --winding;
    }
    if (winding != (turn > 0 ? 0 : 1)) return false;
  }
  return true;
}

}  // namespace sdmesh::detail
