#include "patches/surface_domain.h"

#include <algorithm>
#include <cstring>
#include <vector>
#include <string>
#include <tuple>

#include <sdmesh/error.h>

#include "core/edge_map.h"
#include "patches/local_segments.h"
#include "core/predicates.h"
#include "core/vec3.h"

namespace sdmesh::detail {
namespace {

// Embedded segments of a surface patch that cross: an InputError naming both.
// Two segments without a shared end cross where they come closer than a quarter
// of the shorter one and meet in the plane their directions span (the surface's
// tangent plane there). A sweep along x over the segments' boxes, O(k log k) plus
// the pairs whose boxes overlap in x.
void refuse_crossing_curves(const Model& model, std::size_t p, const SurfacePatch& patch) {
  const auto& C = patch.problem.constraints;
  const auto& P = patch.problem.points;
  if (C.size() < 2) return;
  std::vector<std::uint32_t> order(C.size());
  for (std::uint32_t i = 0; i < order.size(); ++i) order[i] = i;
  auto x_lo = [&](std::uint32_t i) { return std::min(P[C[i][0]].x, P[C[i][1]].x); };
  auto x_hi = [&](std::uint32_t i) { return std::max(P[C[i][0]].x, P[C[i][1]].x); };
  std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
    return x_lo(a) != x_lo(b) ? x_lo(a) < x_lo(b) : a < b;
  });
  auto cross_on_surface = [&](const std::array<std::uint32_t, 2>& s, const std::array<std::uint32_t, 2>& t) {
    if (s[0] == t[0] || s[0] == t[1] || s[1] == t[0] || s[1] == t[1]) return false;
    const Vec3 &a = P[s[0]], &b = P[s[1]], &c = P[t[0]], &d = P[t[1]];
    const Vec3 u = b - a, v = d - c, n = cross(u, v);
    if (!(norm(n) > 0)) return false;  // parallel: they cannot cross
    // Where each segment meets the other's side of the plane spanned by u and v.
    const Vec3 e1 = normalized(u), e2 = normalized(cross(n, u));
    auto flat = [&](const Vec3& q) { return Vec2{dot(q - a, e1), dot(q - a, e2)}; };
    const Vec2 A = flat(a), B = flat(b), Cc = flat(c), D = flat(d);
    const int o1 = orient2d(A, B, Cc), o2 = orient2d(A, B, D), o3 = orient2d(Cc, D, A), o4 = orient2d(Cc, D, B);
    if (!(o1 * o2 <= 0 && o3 * o4 <= 0)) return false;
    const double gap = std::abs(dot(c - a, normalized(n)));  // their distance across that plane
    return gap <= 0.25 * std::min(norm(u), norm(v));
  };
  std::vector<std::uint32_t> active;
  for (std::uint32_t i : order) {
    std::size_t k = 0;
    for (std::uint32_t j : active)
      if (x_hi(j) >= x_lo(i)) active[k++] = j;
    active.resize(k);
    for (std::uint32_t j : active) {
      if (!cross_on_surface(C[i], C[j])) continue;
      auto name = [&](std::uint32_t s) {
        return std::to_string(patch.global[C[s][0]]) + "-" + std::to_string(patch.global[C[s][1]]);
      };
      const std::uint32_t first = std::min(i, j), second = std::max(i, j);
      throw InputError(model.source.file, p < model.source.patch_line.size() ? model.source.patch_line[p] : 0,
                       "patch " + std::to_string(p) + ": embedded segment " + name(first) +
                           " intersects embedded segment " + name(second));
    }
    active.push_back(i);
  }
}

}  // namespace

SurfacePatch make_surface_patch(const PreparedModel& prepared, std::size_t p) {
  const Model& model = *prepared.model;
  SurfacePatch out;
  // Local indices: the loop points in the order the loops meet them (a seam run
  // twice keeps one index), then the embedded curves' points, then the interior
  // points.
  std::size_t n_loop = 0;
  for (const auto& loop : prepared.loops[p]) n_loop += loop.size();
  EdgeMap local_of(n_loop);
  out.global.reserve(n_loop + prepared.interior[p].size());
  out.problem.points.reserve(n_loop + prepared.interior[p].size());
  auto add = [&](std::uint32_t g) {
    out.global.push_back(g);
    const Point3& q = model.points[g];
    out.problem.points.push_back({q.x, q.y, q.z});
  };
  for (const auto& loop : prepared.loops[p]) {
    std::vector<std::uint32_t> l;
    l.reserve(loop.size());
    for (std::uint32_t g : loop) {
      std::uint32_t v = local_of.find(g);
      if (v == EdgeMap::kNone) {
        v = static_cast<std::uint32_t>(out.global.size());
        local_of.insert(g, v);
        add(g);
      }
      l.push_back(v);
    }
    out.problem.loops.push_back(std::move(l));
  }
  // The embedded curves' points (once each, where chains meet, close or touch a
  // loop), and the curves' segments as constraints in local indices.
  out.problem.constraints = local_segments(prepared.embedded[p], local_of, out.global, add);
  // Interior points are never on a curve (check_model: a curve point has owner -1).
  for (std::uint32_t g : prepared.interior[p]) add(g);

  refuse_crossing_curves(model, p, out);

  // Distinct points: the mesher needs every point to be a place of its own. First
  // an open-addressing table of 64-bit hashes of the coordinates (equal points hash
  // alike; coordinates compared only where hashes match), O(n); only where two
  // points are equal does the sort by coordinates run that names the pair (the
  // first in coordinate order, as before).
  const auto& P = out.problem.points;
  auto bits = [](double v) {
    std::uint64_t b;
    std::memcpy(&b, &v, sizeof b);
    return v == 0 ? std::uint64_t{0} : b;  // -0 and +0 are one place
  };
  std::size_t capacity = 16;
  while (capacity < 2 * P.size()) capacity *= 2;
  constexpr std::uint32_t kEmpty = ~std::uint32_t{0};
  std::vector<std::uint32_t> table(capacity, kEmpty);
  std::vector<std::uint64_t> hash_of(P.size());
  bool any_equal = false;
  for (std::uint32_t i = 0; i < P.size() && !any_equal; ++i) {
    std::uint64_t h = bits(P[i].x) * 0x9E3779B97F4A7C15ull;
    h = (h ^ (h >> 29) ^ bits(P[i].y)) * 0xBF58476D1CE4E5B9ull;
    h = (h ^ (h >> 31) ^ bits(P[i].z)) * 0x94D049BB133111EBull;
    h ^= h >> 32;
    hash_of[i] = h;
    std::size_t at = h & (capacity - 1);
    for (; table[at] != kEmpty; at = (at + 1) & (capacity - 1)) {
      const std::uint32_t j = table[at];
      if (hash_of[j] == h && P[j].x == P[i].x && P[j].y == P[i].y && P[j].z == P[i].z) any_equal = true;
    }
    table[at] = i;
  }
  if (!any_equal) return out;
  std::vector<std::uint32_t> order(P.size());
  for (std::uint32_t i = 0; i < order.size(); ++i) order[i] = i;
  auto key = [&](std::uint32_t i) { return std::make_tuple(P[i].x, P[i].y, P[i].z, i); };
  std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return key(a) < key(b); });
  for (std::size_t k = 1; k < order.size(); ++k) {
    const Vec3 &a = P[order[k - 1]], &b = P[order[k]];
    if (a.x == b.x && a.y == b.y && a.z == b.z) {
      const std::uint32_t ga = std::min(out.global[order[k - 1]], out.global[order[k]]);
      const std::uint32_t gb = std::max(out.global[order[k - 1]], out.global[order[k]]);
      const long line = gb < model.source.point_line.size() ? model.source.point_line[gb] : 0;
      throw InputError(model.source.file, line,
                       "point " + std::to_string(gb) + " has the same coordinates as point " +
                           std::to_string(ga));
    }
  }
  return out;
}

}  // namespace sdmesh::detail
