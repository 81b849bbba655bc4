// The surface mesher's own checks of a patch's triangles (core/surface_checks.h).
#include "core/surface_checks.h"

#include <algorithm>

#include "core/edge_map.h"
#include "core/vec3.h"

namespace sdmesh::detail {

// Whether the patch's triangles are what a closed front must give: every point a
// vertex, each directed edge once, each edge run both ways or a loop segment run its
// loop's way, every loop segment used, and one fan of triangles around each point.
// O(T). An empty string when so, else what is wrong.
std::string unsound(const SurfaceProblem& problem, const std::vector<std::array<std::uint32_t, 3>>& tris) {
  const std::size_t n = problem.points.size();
  std::size_t n_loop = 0;
  for (const auto& l : problem.loops) n_loop += l.size();
  EdgeMap directed(3 * tris.size() + 16), loop(2 * n_loop + 16);
  for (const auto& l : problem.loops)
    for (std::size_t i = 0; i < l.size(); ++i) loop.insert(edge_key(l[i], l[(i + 1) % l.size()]), 1);
  std::vector<std::uint32_t> n_at(n + 1, 0);
  for (std::uint32_t t = 0; t < tris.size(); ++t) {
    for (int k = 0; k < 3; ++k) {
      const std::uint64_t key = edge_key(tris[t][k], tris[t][(k + 1) % 3]);
      if (directed.find(key) != EdgeMap::kNone) return "an edge used twice the same way";
      directed.insert(key, 3 * t + k);
      ++n_at[tris[t][k]];
    }
  }
  for (std::uint32_t v = 0; v < n; ++v)
    if (n_at[v] == 0) return "point " + std::to_string(v) + " was not reached by the front";
  for (const auto& l : problem.loops)
    for (std::size_t i = 0; i < l.size(); ++i)
      if (directed.find(edge_key(l[i], l[(i + 1) % l.size()])) == EdgeMap::kNone) return "a loop segment left open";
  for (const auto& t : tris)
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t a = t[k], b = t[(k + 1) % 3];
      if (directed.find(edge_key(b, a)) == EdgeMap::kNone && loop.find(edge_key(a, b)) == EdgeMap::kNone)
        return "an open edge inside the patch";
    }
  // One fan per point: walk around each point from one of its triangles, across
  // the edges run both ways, both ways round; the walk must meet all of them.
  std::vector<std::uint32_t> start(n + 1, 0);
  for (std::uint32_t v = 0; v < n; ++v) start[v + 1] = start[v] + n_at[v];
  std::vector<std::uint32_t> corner(start[n]), fill(start.begin(), start.end() - 1);
  for (std::uint32_t t = 0; t < tris.size(); ++t)
    for (std::uint32_t k = 0; k < 3; ++k) corner[fill[tris[t][k]]++] = 3 * t + k;
  for (std::uint32_t v = 0; v < n; ++v) {
    const std::uint32_t first = corner[start[v]];
    std::uint32_t seen = 1;
    bool closed = false;
    // Forward: across the edge c -> v of triangle (v, b, c) into the triangle with v -> c.
    for (std::uint32_t h = first;;) {
      const auto& t = tris[h / 3];
      const std::uint32_t c = t[(h % 3 + 2) % 3];
      const std::uint32_t across = directed.find(edge_key(v, c));
      if (across == EdgeMap::kNone) break;  // c -> v is a loop segment: the fan's end
      h = across;  // corner of v in that triangle (v -> c starts at v)
      if (h == first) {
        closed = true;
        break;
      }
      ++seen;
    }
    if (!closed) {
      // An open fan: also walk backwards from the first triangle.
      for (std::uint32_t h = first;;) {
        const auto& t = tris[h / 3];
        const std::uint32_t b = t[(h % 3 + 1) % 3];
        const std::uint32_t across = directed.find(edge_key(b, v));
        if (across == EdgeMap::kNone) break;
        h = 3 * (across / 3) + (across % 3 + 1) % 3;  // b -> v ends at v: v's corner is next
        if (h == first) break;
        ++seen;
      }
    }
    if (seen != n_at[v]) return "point " + std::to_string(v) + " has more than one fan of triangles";
  }
  return {};
}

// The interior edges (not loop segments) whose two triangles break Definition 4 d)
// (each one's sphere, centred in its plane, holds the other's far corner). O(T).
std::size_t count_d_violations(const SurfaceProblem& problem,
                               const std::vector<std::array<std::uint32_t, 3>>& tris) {
  EdgeMap directed(3 * tris.size() + 16);
  for (std::uint32_t t = 0; t < tris.size(); ++t)
    for (std::uint32_t k = 0; k < 3; ++k) directed.insert(edge_key(tris[t][k], tris[t][(k + 1) % 3]), 3 * t + k);
  std::size_t n_loop = 0;
  for (const auto& l : problem.loops) n_loop += l.size();
  EdgeMap loop(2 * n_loop + 16);
  for (const auto& l : problem.loops)
    for (std::size_t i = 0; i < l.size(); ++i) {
      const std::uint32_t a = l[i], b = l[(i + 1) % l.size()];
      loop.insert(edge_key(std::min(a, b), std::max(a, b)), 1);
    }
  const auto& P = problem.points;
  auto holds = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t q) {
    Vec3 centre;
    double r2;
    return plane_circumsphere(P[a], P[b], P[c], centre, r2) && strictly_inside_sphere(P[a], centre, r2, P[q]);
  };
  std::size_t bad = 0;
  for (std::uint32_t t = 0; t < tris.size(); ++t)
    for (std::uint32_t k = 0; k < 3; ++k) {
      const std::uint32_t u = tris[t][k], v = tris[t][(k + 1) % 3], c = tris[t][(k + 2) % 3];
      if (u > v || loop.find(edge_key(u, v)) != EdgeMap::kNone) continue;  // each edge once
      const std::uint32_t h = directed.find(edge_key(v, u));
      if (h == EdgeMap::kNone) continue;
      const std::uint32_t d = tris[h / 3][(h % 3 + 2) % 3];
      if (holds(u, v, c, d) && holds(v, u, d, c)) ++bad;
    }
  return bad;
}

}  // namespace sdmesh::detail
