// Exact triangle-triangle tests behind a hashed uniform grid (check/self_intersection.h).
//
// Two closed triangles in space meet exactly when an edge of one meets the other
// (the ends of the segment they share on their planes' line lie on edges; in a
// common plane an overlap shows as a crossing of edges or a vertex inside). A
// segment meets a triangle when its ends are not strictly on one side of the
// triangle's plane and the line through it passes the triangle (three orient3d
// signs not of both strict signs), or, when segment and triangle are coplanar, in
// a projection to the plane of two coordinates in which the triangle keeps its
// area. Every decision is an exact orient3d or orient2d sign.
#include "check/self_intersection.h"

#include <algorithm>
#include <cmath>

#include "core/predicates.h"

namespace sdmesh::detail {
namespace {

/// p without coordinate `axis`, in cyclic order (so a projection keeps or flips
/// every orientation alike).
Vec2 project(const Vec3& p, int axis) {
  switch (axis) {
    case 0: return {p.y, p.z};
    case 1: return {p.z, p.x};
    default: return {p.x, p.y};
  }
}

/// An axis whose projection keeps a, b, c non-collinear (the normal's largest
/// component first), or -1 when they are collinear.
int projection_axis(const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 n = cross(b - a, c - a);
  const double m[3] = {std::fabs(n.x), std::fabs(n.y), std::fabs(n.z)};
  int order[3] = {0, 1, 2};
  std::sort(order, order + 3, [&m](int i, int j) { return m[i] > m[j]; });
  for (int k : order)
    if (orient2d(project(a, k), project(b, k), project(c, k)) != 0) return k;
  return -1;
}

/// u lies in the box of p, q; for u collinear with p, q: u on the closed segment.
bool within(const Vec2& p, const Vec2& q, const Vec2& u) {
  return std::min(p.x, q.x) <= u.x && u.x <= std::max(p.x, q.x) && std::min(p.y, q.y) <= u.y &&
         u.y <= std::max(p.y, q.y);
}

/// Closed segments pq and uv share a point.
bool segments_meet(const Vec2& p, const Vec2& q, const Vec2& u, const Vec2& v) {
  const int d1 = orient2d(p, q, u), d2 = orient2d(p, q, v);
  const int d3 = orient2d(u, v, p), d4 = orient2d(u, v, q);
  if (d1 * d2 < 0 && d3 * d4 < 0) return true;
  return (d1 == 0 && within(p, q, u)) || (d2 == 0 && within(p, q, v)) || (d3 == 0 && within(u, v, p)) ||
         (d4 == 0 && within(u, v, q));
}

/// p lies in the closed triangle a, b, c of orientation turn (+1 or -1).
bool in_triangle(const Vec2& p, const Vec2& a, const Vec2& b, const Vec2& c, int turn) {
  return orient2d(a, b, p) * turn >= 0 && orient2d(b, c, p) * turn >= 0 && orient2d(c, a, p) * turn >= 0;
}

/// The closed segment pq meets the closed, non-degenerate triangle abc, all in one plane.
bool segment_meets_triangle_2d(const Vec2& p, const Vec2& q, const Vec2& a, const Vec2& b, const Vec2& c) {
  const int turn = orient2d(a, b, c);
  return in_triangle(p, a, b, c, turn) || in_triangle(q, a, b, c, turn) || segments_meet(p, q, a, b) ||
         segments_meet(p, q, b, c) || segments_meet(p, q, c, a);
}

/// The closed segment pq meets the closed, non-degenerate triangle abc.
bool segment_meets_triangle(const Vec3& p, const Vec3& q, const Vec3& a, const Vec3& b, const Vec3& c,
                            bool planar) {
  if (!planar) {
    const int sp = orient3d(a, b, c, p), sq = orient3d(a, b, c, q);
    if (sp * sq > 0) return false;
    if (sp != 0 || sq != 0) {
      // The segment crosses (or ends on) the plane in one point: inside the
      // triangle when the line through p, q passes no edge on the outside.
      const int s1 = orient3d(p, q, a, b), s2 = orient3d(p, q, b, c), s3 = orient3d(p, q, c, a);
      return !((s1 > 0 || s2 > 0 || s3 > 0) && (s1 < 0 || s2 < 0 || s3 < 0));
    }
  }
  const int k = planar ? 2 : projection_axis(a, b, c);
  return segment_meets_triangle_2d(project(p, k), project(q, k), project(a, k), project(b, k), project(c, k));
}

/// Whether d, e and f lie strictly on one side of the plane through a, b, c.
bool strictly_one_side(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d, const Vec3& e,
                       const Vec3& f) {
  const int s1 = orient3d(a, b, c, d);
  if (s1 == 0) return false;
  return orient3d(a, b, c, e) == s1 && orient3d(a, b, c, f) == s1;
}

/// A triangle's bounding box.
struct Box {
  double lo[3], hi[3];
};

/// One triangle in one grid cell.
struct CellEntry {
  std::uint64_t key;  // cell (i, j, k) as i << 42 | j << 21 | k
  std::uint32_t tri;
};

}  // namespace

bool is_degenerate_triangle(const Vec3& a, const Vec3& b, const Vec3& c) {
  return projection_axis(a, b, c) < 0;
}

bool triangles_meet_improperly(const std::vector<Vec3>& P, const std::array<std::uint32_t, 3>& s,
                               const std::array<std::uint32_t, 3>& t, bool planar) {
  // Which corners the two share: in_t[i] says whether s[i] is a corner of t, in_s[j] the converse.
  bool in_t[3] = {false, false, false}, in_s[3] = {false, false, false};
  int n_shared = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (s[i] == t[j]) {
        in_t[i] = in_s[j] = true;
        ++n_shared;
      }
  if (n_shared >= 3) return true;  // the same triangle twice
  if (n_shared == 2) {
    // They share edge uv: only two coplanar triangles on the same side of it overlap.
    int is = 0, it = 0;
    while (in_t[is]) ++is;
    while (in_s[it]) ++it;
    const Vec3 &u = P[s[(is + 1) % 3]], &v = P[s[(is + 2) % 3]], &c = P[s[is]], &d = P[t[it]];
    if (!planar && orient3d(u, v, c, d) != 0) return false;
    const int k = planar ? 2 : projection_axis(u, v, c);
    const Vec2 pu = project(u, k), pv = project(v, k);
    return orient2d(pu, pv, project(c, k)) * orient2d(pu, pv, project(d, k)) > 0;
  }
  if (n_shared == 1) {
    // They share a: they meet elsewhere exactly when the edge of one opposite a
    // meets the other (the piece of the planes' line both hold starts at a).
    int is = 0, it = 0;
    while (!in_t[is]) ++is;
    while (!in_s[it]) ++it;
    const Vec3 &b = P[s[(is + 1) % 3]], &c = P[s[(is + 2) % 3]];
    const Vec3 &d = P[t[(it + 1) % 3]], &e = P[t[(it + 2) % 3]];
    return segment_meets_triangle(d, e, P[s[0]], P[s[1]], P[s[2]], planar) ||
           segment_meets_triangle(b, c, P[t[0]], P[t[1]], P[t[2]], planar);
  }
  const Vec3 &a = P[s[0]], &b = P[s[1]], &c = P[s[2]];
  const Vec3 &d = P[t[0]], &e = P[t[1]], &f = P[t[2]];
  if (!planar && (strictly_one_side(a, b, c, d, e, f) || strictly_one_side(d, e, f, a, b, c))) return false;
  return segment_meets_triangle(d, e, a, b, c, planar) || segment_meets_triangle(e, f, a, b, c, planar) ||
         segment_meets_triangle(f, d, a, b, c, planar) || segment_meets_triangle(a, b, d, e, f, planar) ||
         segment_meets_triangle(b, c, d, e, f, planar) || segment_meets_triangle(c, a, d, e, f, planar);
}

SelfIntersections find_self_intersections(const std::vector<Vec3>& P,
                                          const std::vector<std::array<std::uint32_t, 3>>& tris,
                                          bool planar, std::size_t max_examples) {
  SelfIntersections out;
  std::vector<Box> box(tris.size());
  std::vector<std::uint32_t> live;  // the non-degenerate triangles
  live.reserve(tris.size());
  double glo[3] = {HUGE_VAL, HUGE_VAL, HUGE_VAL}, ghi[3] = {-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
  double extent_sum = 0;
  for (std::uint32_t t = 0; t < tris.size(); ++t) {
    const Vec3 &a = P[tris[t][0]], &b = P[tris[t][1]], &c = P[tris[t][2]];
    if (is_degenerate_triangle(a, b, c)) continue;
    Box& x = box[t];
    const double ca[3] = {a.x, a.y, a.z}, cb[3] = {b.x, b.y, b.z}, cc[3] = {c.x, c.y, c.z};
    double extent = 0;
    for (int k = 0; k < 3; ++k) {
      x.lo[k] = std::min({ca[k], cb[k], cc[k]});
      x.hi[k] = std::max({ca[k], cb[k], cc[k]});
      glo[k] = std::min(glo[k], x.lo[k]);
      ghi[k] = std::max(ghi[k], x.hi[k]);
      extent = std::max(extent, x.hi[k] - x.lo[k]);
    }
    extent_sum += extent;
    live.push_back(t);
  }
  if (live.size() < 2) return out;

  // Cells about 1.5 mean box extents wide, at most 2^20 per axis (21-bit keys),
  // and coarser while the triangles would need more than 8 cell entries each on
  // average (which bounds memory by O(T) on graded meshes).
  const double span = std::max({ghi[0] - glo[0], ghi[1] - glo[1], ghi[2] - glo[2]});
  double cell = std::max(1.5 * extent_sum / static_cast<double>(live.size()), span * 0x1p-20);
  if (!(cell > 0)) cell = 1;
  std::uint32_t n_cells[3];
  const auto index = [&](double v, int k) {
    const double i = std::floor((v - glo[k]) / cell);
    return static_cast<std::uint32_t>(std::min<double>(std::max(i, 0.0), n_cells[k] - 1.0));
  };
  std::size_t n_entries = 0;
  for (;;) {
    for (int k = 0; k < 3; ++k)
      n_cells[k] = static_cast<std::uint32_t>(std::min(std::floor((ghi[k] - glo[k]) / cell) + 1.0, 0x1p21 - 1));
    n_entries = 0;
    for (std::uint32_t t : live) {
      std::size_t n = 1;
      for (int k = 0; k < 3; ++k) n *= index(box[t].hi[k], k) - index(box[t].lo[k], k) + 1;
      n_entries += n;
      if (n_entries > 8 * live.size()) break;  // too fine (and no overflow of the sum)
    }
    if (n_entries <= 8 * live.size()) break;
    cell *= 2;
  }

  // Hash the cells into 2^bits buckets and counting-sort the entries by bucket.
  int bits = 1;
  while ((std::size_t{1} << bits) < n_entries) ++bits;
  const auto bucket = [bits](std::uint64_t key) {
    return static_cast<std::size_t>((key * 0x9e3779b97f4a7c15ULL) >> (64 - bits));
  };
  const auto for_each_cell = [&](std::uint32_t t, auto&& visit) {
    const std::uint32_t i0 = index(box[t].lo[0], 0), i1 = index(box[t].hi[0], 0);
    const std::uint32_t j0 = index(box[t].lo[1], 1), j1 = index(box[t].hi[1], 1);
    const std::uint32_t k0 = index(box[t].lo[2], 2), k1 = index(box[t].hi[2], 2);
    for (std::uint64_t i = i0; i <= i1; ++i)
      for (std::uint64_t j = j0; j <= j1; ++j)
        for (std::uint64_t k = k0; k <= k1; ++k) visit((i << 42) | (j << 21) | k);
  };
  std::vector<std::uint32_t> start((std::size_t{1} << bits) + 1, 0);
  for (std::uint32_t t : live) for_each_cell(t, [&](std::uint64_t key) { ++start[bucket(key) + 1]; });
  for (std::size_t b = 1; b < start.size(); ++b) start[b] += start[b - 1];
  std::vector<CellEntry> entries(n_entries);
  {
    std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
    for (std::uint32_t t : live)
      for_each_cell(t, [&](std::uint64_t key) { entries[fill[bucket(key)]++] = {key, t}; });
  }

  // Each overlapping pair is tested once: in the cell holding the low corner of
  // the intersection of the two boxes (a cell both boxes cover).
  for (std::size_t b = 0; b + 1 < start.size(); ++b) {
    for (std::uint32_t x = start[b]; x < start[b + 1]; ++x) {
      const CellEntry& ex = entries[x];
      const Box& bx = box[ex.tri];
      for (std::uint32_t y = x + 1; y < start[b + 1]; ++y) {
        const CellEntry& ey = entries[y];
        if (ey.key != ex.key) continue;  // another cell in the same bucket
        const Box& by = box[ey.tri];
        bool overlap = true;
        for (int k = 0; k < 3 && overlap; ++k) overlap = bx.lo[k] <= by.hi[k] && by.lo[k] <= bx.hi[k];
        if (!overlap) continue;
        const std::uint64_t low_corner = (std::uint64_t{index(std::max(bx.lo[0], by.lo[0]), 0)} << 42) |
                                         (std::uint64_t{index(std::max(bx.lo[1], by.lo[1]), 1)} << 21) |
                                         index(std::max(bx.lo[2], by.lo[2]), 2);
        if (low_corner != ex.key) continue;
        if (!triangles_meet_improperly(P, tris[ex.tri], tris[ey.tri], planar)) continue;
        ++out.n_pairs;
        if (out.examples.size() < max_examples)
          out.examples.push_back({std::min(ex.tri, ey.tri), std::max(ex.tri, ey.tri)});
      }
    }
  }
  std::sort(out.examples.begin(), out.examples.end());
  return out;
}

}  // namespace sdmesh::detail
