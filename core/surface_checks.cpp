// The surface mesher's own checks of a patch's triangles (core/surface_checks.h).
#include "core/surface_checks.h"

#include <algorithm>

#include "core/edge_map.h"
#include "core/tolerances.h"
#include "core/vec3.h"

namespace sdmesh::detail {

// Whether the patch's triangles are what a closed front must give: every point a
// vertex, each directed edge once, each edge run both ways or a loop segment run its
// loop's way, every loop segment used, and one fan of triangles around each point.
// O(T). An empty string when so, else what is wrong.
std::string unsound(const SurfaceProblem& problem, const std::vector<std::array<std::uint32_t, 3>>& tris,
                    std::array<std::uint32_t, 2>* segment) {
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
  for (const auto& c : problem.constraints)
    if (directed.find(edge_key(c[0], c[1])) == EdgeMap::kNone || directed.find(edge_key(c[1], c[0])) == EdgeMap::kNone) {
      if (segment) *segment = c;
      return "leaves an embedded segment (this one) that is not an edge with a triangle on each side";
    }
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

EdgeMap fixed_edges(const SurfaceProblem& problem) {
  std::size_t n_loop = 0;
  for (const auto& l : problem.loops) n_loop += l.size();
  EdgeMap fixed(2 * (n_loop + problem.constraints.size()) + 16);
  for (const auto& l : problem.loops)
    for (std::size_t i = 0; i < l.size(); ++i) {
      const std::uint32_t a = l[i], b = l[(i + 1) % l.size()];
      fixed.insert(edge_key(std::min(a, b), std::max(a, b)), 1);
    }
  for (const auto& c : problem.constraints) fixed.insert(edge_key(std::min(c[0], c[1]), std::max(c[0], c[1])), 1);
  return fixed;
}

// The interior edges (not loop or embedded segments) whose two triangles break Definition 4 d)
// (each one's sphere, centred in its plane, holds the other's far corner). O(T).
std::size_t count_d_violations(const SurfaceProblem& problem,
                               const std::vector<std::array<std::uint32_t, 3>>& tris) {
  EdgeMap directed(3 * tris.size() + 16);
  for (std::uint32_t t = 0; t < tris.size(); ++t)
    for (std::uint32_t k = 0; k < 3; ++k) directed.insert(edge_key(tris[t][k], tris[t][(k + 1) % 3]), 3 * t + k);
  const EdgeMap loop = fixed_edges(problem);  // loop and embedded segments
  const auto& P = problem.points;
  auto holds = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t q) {
    return sphere_holds(P[a], P[b], P[c], P[q]);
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

// What we add after the front closes: where the balls of Theorem 6 (centred in
// the plane of the triangle behind) and those of Definition 4 d) (centred in each
// triangle's own plane) disagree, which happens where the cloud is not smooth,
// an interior edge can break d). Such an edge is flipped when the flip removes
// the violation, keeps both triangles turned the same way (no fold, no overlap),
// and creates no duplicate edge. Loop segments are constraints and never flip.
// Bound: at most 4T flips. Returns the number of flips.
std::size_t repair_by_flips(const std::vector<Vec3>& pts, const EdgeMap& constraints,
                            const std::vector<std::uint32_t>& rank, std::vector<std::uint64_t> suspects,
                            std::vector<std::array<std::uint32_t, 3>>& triangles) {
  const std::size_t n_tri = triangles.size();
  EdgeMap half(3 * n_tri + 16);  // directed edge u -> v: 3 * triangle + corner
  for (std::uint32_t t = 0; t < n_tri; ++t)
    for (std::uint32_t k = 0; k < 3; ++k)
      half.insert(edge_key(triangles[t][k], triangles[t][(k + 1) % 3]), 3 * t + k);
  // An undirected edge is keyed with its end of smaller tree rank first, which
  // decides the order the queue takes its edges in.
  auto undirected = [&](std::uint32_t x, std::uint32_t y) {
    return rank[x] < rank[y] ? edge_key(x, y) : edge_key(y, x);
  };
  std::vector<std::uint64_t> queue = std::move(suspects);
  for (auto& key : queue) key = undirected(static_cast<std::uint32_t>(key >> 32), static_cast<std::uint32_t>(key));
  auto holds = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t q) {
    return sphere_holds(pts[a], pts[b], pts[c], pts[q]);
  };
  std::size_t flips = 0;
  const std::size_t max_flips = 4 * n_tri;
  while (!queue.empty() && flips < max_flips) {
    const std::uint64_t key = queue.back();
    queue.pop_back();
    const std::uint32_t u = static_cast<std::uint32_t>(key >> 32), v = static_cast<std::uint32_t>(key);
    if (constraints.find(edge_key(std::min(u, v), std::max(u, v))) != EdgeMap::kNone) continue;
    const std::uint32_t h1 = half.find(edge_key(u, v)), h2 = half.find(edge_key(v, u));
    if (h1 == EdgeMap::kNone || h2 == EdgeMap::kNone) continue;
    const std::uint32_t t1 = h1 / 3, t2 = h2 / 3;
    const std::uint32_t c = triangles[t1][(h1 % 3 + 2) % 3];  // t1 = (u, v, c)
    const std::uint32_t d = triangles[t2][(h2 % 3 + 2) % 3];  // t2 = (v, u, d)
    if (c == d || !holds(u, v, c, d) || !holds(v, u, d, c)) continue;
    if (half.find(edge_key(c, d)) != EdgeMap::kNone || half.find(edge_key(d, c)) != EdgeMap::kNone)
      continue;
    // New triangles (c, u, d) and (d, v, c) keep the quad's boundary directions.
    const Vec3 n_old = normalized(cross(pts[v] - pts[u], pts[c] - pts[u])) +
                       normalized(cross(pts[u] - pts[v], pts[d] - pts[v]));
    const Vec3 n1 = cross(pts[u] - pts[c], pts[d] - pts[c]);
    const Vec3 n2 = cross(pts[v] - pts[d], pts[c] - pts[d]);
    if (!(dot(n1, n_old) > 0) || !(dot(n2, n_old) > 0) || !(dot(n1, n2) > 0)) continue;
    // Nor may a new triangle fold (over 150 degrees) against its neighbour across
    // the quad's sides: (c, u, d) has sides c -> u and u -> d, (d, v, c) has d -> v
    // and v -> c; the neighbours run them the other way.
    auto folds_across = [&](const Vec3& n, std::uint32_t x, std::uint32_t y) {
      const std::uint32_t h = half.find(edge_key(y, x));
      if (h == EdgeMap::kNone) return false;
      const auto& t = triangles[h / 3];
      return normals_fold(n, cross(pts[t[1]] - pts[t[0]], pts[t[2]] - pts[t[0]]));
    };
    if (folds_across(n1, c, u) || folds_across(n1, u, d) || folds_across(n2, d, v) || folds_across(n2, v, c))
      continue;
    if (holds(c, u, d, v) && holds(d, v, c, u)) continue;  // no better
    triangles[t1] = {c, u, d};
    triangles[t2] = {d, v, c};
    half.erase(edge_key(u, v));
    half.erase(edge_key(v, u));
    for (std::uint32_t t : {t1, t2})
      for (std::uint32_t k = 0; k < 3; ++k)
        half.insert(edge_key(triangles[t][k], triangles[t][(k + 1) % 3]), 3 * t + k);
    for (auto [x, y] : {std::pair{c, u}, std::pair{u, d}, std::pair{d, v}, std::pair{v, c}})
      queue.push_back(undirected(x, y));
    ++flips;
  }
  return flips;
}

}  // namespace sdmesh::detail
