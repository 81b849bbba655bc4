#pragma once
// Helpers shared by bench_peers and bench_scaling: a balanced multipatch plane
// model (the library has no balanced 8..64-patch generator), the figures both
// benches print for any triangle list (holes, smallest angle), timing and
// medians (from tools/timing.h). Header-only, bench-only.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <unordered_map>
#include <vector>

#include <sdmesh/model.h>

#include "tools/timing.h"

namespace sdmesh::bench {

using Triangle = std::array<std::uint32_t, 3>;
// Timing and medians come from tools/timing.h (shared with the CLI).
using tools::Clock;
using tools::median;
using tools::seconds_since;

/// A g x g grid of unit square plane patches sharing their seams: about n_points
/// points in all, a lattice of spacing h = 1/m per cell (m points per cell side)
/// whose interior points are jittered by up to 0.3 h (seeded splitmix64), seam
/// points exact. Curves: every cell side; patch (i, j) (index j*g + i, tag + 1)
/// has the loop bottom, right, top (reversed), left (reversed): counter-clockwise.
/// Balanced: every patch holds (m - 1)^2 interior points.
inline Model generate_plane_tiles(int g, double n_points, std::uint64_t seed = 1) {
  const int m = std::max(2, static_cast<int>(std::lround((std::sqrt(n_points) - 1) / g)));
  const int side = g * m + 1;  // points per row
  const double h = 1.0 / m;
  Model model;
  model.source.file = "plane-tiles";
  model.points.reserve(static_cast<std::size_t>(side) * side);
  model.owner.reserve(model.points.capacity());
  std::uint64_t state = seed;
  const auto uniform = [&state] {  // splitmix64, [0, 1)
    std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return static_cast<double>((z ^ (z >> 31)) >> 11) * 0x1.0p-53;
  };
  for (int j = 0; j < side; ++j)
    for (int i = 0; i < side; ++i) {
      const bool seam = i % m == 0 || j % m == 0;
      double x = i * h, y = j * h;
      if (!seam) {
        x += (uniform() - 0.5) * 0.6 * h;
        y += (uniform() - 0.5) * 0.6 * h;
      }
      model.points.push_back({x, y, 0.0});
      model.owner.push_back(seam ? -1 : (j / m) * g + (i / m));
    }
  const auto id = [side](int i, int j) { return static_cast<std::uint32_t>(j * side + i); };
  // Horizontal curves h(ci, lj) = lj*g + ci, left to right; vertical curves
  // v(li, cj) = g*(g+1) + li*g + cj, bottom to top.
  for (int lj = 0; lj <= g; ++lj)
    for (int ci = 0; ci < g; ++ci) {
      Curve c;
      for (int k = 0; k <= m; ++k) c.points.push_back(id(ci * m + k, lj * m));
      model.curves.push_back(std::move(c));
    }
  for (int li = 0; li <= g; ++li)
    for (int cj = 0; cj < g; ++cj) {
      Curve c;
      for (int k = 0; k <= m; ++k) c.points.push_back(id(li * m, cj * m + k));
      model.curves.push_back(std::move(c));
    }
  const auto hc = [g](int ci, int lj) { return static_cast<std::uint32_t>(lj * g + ci); };
  const auto vc = [g](int li, int cj) { return static_cast<std::uint32_t>(g * (g + 1) + li * g + cj); };
  for (int cj = 0; cj < g; ++cj)
    for (int ci = 0; ci < g; ++ci) {
      Patch p;
      p.tag = cj * g + ci + 1;
      p.loops.push_back(Loop{{CurveRef{hc(ci, cj), false}, CurveRef{vc(ci + 1, cj), false},
                              CurveRef{hc(ci, cj + 1), true}, CurveRef{vc(ci, cj), true}}});
      model.patches.push_back(std::move(p));
    }
  return model;
}

inline std::uint64_t edge_key(std::uint32_t a, std::uint32_t b) {
  if (a > b) std::swap(a, b);
  return (static_cast<std::uint64_t>(a) << 32) | b;
}

/// What a triangle list looks like against its model.
struct MeshFigures {
  std::size_t n_triangles = 0;
  std::size_t n_unused_points = 0;     ///< input points in no triangle
  std::size_t n_open_edges = 0;        ///< edges used once that are not a free input loop segment
  std::size_t n_holes = 0;             ///< loops (connected components) of those edges
  std::size_t n_nonmanifold_edges = 0; ///< edges used more than twice
  double min_angle_deg = 0;
};

/// Counts, for triangles over model.points: unused points; open edges (used by one
/// triangle, not a segment of a loop that only one patch uses: the input's free
/// boundary) and the holes they bound; edges used more than twice; the smallest
/// angle in 3D. O(T) expected.
inline MeshFigures mesh_figures(const Model& model, const std::vector<Triangle>& tris) {
  MeshFigures f;
  f.n_triangles = tris.size();
  // Free input segments: loop segments used by exactly one patch.
  std::unordered_map<std::uint64_t, int> loop_use;
  for (std::size_t p = 0; p < model.patches.size(); ++p)
    for (const auto& loop : patch_loops(model, p))
      for (std::size_t i = 0; i < loop.size(); ++i) ++loop_use[edge_key(loop[i], loop[(i + 1) % loop.size()])];
  std::unordered_map<std::uint64_t, int> use;
  use.reserve(tris.size() * 2);
  std::vector<char> used(model.n_points(), 0);
  double min_angle = 180;
  for (const Triangle& t : tris) {
    for (int k = 0; k < 3; ++k) {
      ++use[edge_key(t[k], t[(k + 1) % 3])];
      used[t[k]] = 1;
    }
    const Point3 p[3] = {model.points[t[0]], model.points[t[1]], model.points[t[2]]};
    for (int k = 0; k < 3; ++k) {
      const Point3 &a = p[k], &b = p[(k + 1) % 3], &c = p[(k + 2) % 3];
      const double ux = b.x - a.x, uy = b.y - a.y, uz = b.z - a.z;
      const double vx = c.x - a.x, vy = c.y - a.y, vz = c.z - a.z;
      const double cx = uy * vz - uz * vy, cy = uz * vx - ux * vz, cz = ux * vy - uy * vx;
      const double angle = std::atan2(std::sqrt(cx * cx + cy * cy + cz * cz), ux * vx + uy * vy + uz * vz);
      min_angle = std::min(min_angle, angle * 180 / 3.14159265358979323846);
    }
  }
  f.min_angle_deg = tris.empty() ? 0 : min_angle;
  f.n_unused_points = static_cast<std::size_t>(std::count(used.begin(), used.end(), 0));
  // Union-find over the endpoints of open edges: one component = one hole.
  std::unordered_map<std::uint32_t, std::uint32_t> parent;
  const auto find = [&parent](std::uint32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  for (const auto& [key, n] : use) {
    if (n > 2) ++f.n_nonmanifold_edges;
    if (n != 1) continue;
    const auto it = loop_use.find(key);
    if (it != loop_use.end() && it->second == 1) continue;  // free input boundary
    ++f.n_open_edges;
    const auto a = static_cast<std::uint32_t>(key >> 32), b = static_cast<std::uint32_t>(key);
    parent.emplace(a, a);
    parent.emplace(b, b);
    const std::uint32_t ra = find(a), rb = find(b);
    if (ra != rb) parent[ra] = rb;
  }
  for (const auto& entry : parent)
    if (find(entry.first) == entry.first) ++f.n_holes;
  return f;
}

}  // namespace sdmesh::bench
