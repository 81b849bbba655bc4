#pragma once
// Brute-force oracles of the spatial structures' tests (tests/core: the point
// grids, the k-d trees): every point looked at, with the structures' own distance
// test, summed in the same order so that a point on the boundary is judged alike.
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/predicates.h"  // Vec2
#include "core/vec3.h"

namespace sdmesh::test {

inline double dist2(const detail::Vec2& c, const detail::Vec2& q) {
  const double dx = c.x - q.x, dy = c.y - q.y;
  double d2 = dx * dx;
  d2 += dy * dy;
  return d2;
}
inline double dist2(const detail::Vec3& c, const detail::Vec3& q) {
  const double dx = c.x - q.x, dy = c.y - q.y, dz = c.z - q.z;
  double d2 = dx * dx;
  d2 += dy * dy;
  d2 += dz * dz;
  return d2;
}

/// The points strictly within r of c (dist2 < r * r), in index order.
template <class P>
std::vector<std::uint32_t> brute_ball(const std::vector<P>& pts, const P& c, double r) {
  std::vector<std::uint32_t> out;
  for (std::uint32_t i = 0; i < pts.size(); ++i)
    if (dist2(c, pts[i]) < r * r) out.push_back(i);
  return out;
}

/// A radius r with r * r equal to the squared distance d2 where one exists near
/// sqrt(d2) (so that a point lies exactly on the boundary of the strict test).
inline double exact_radius(double d2) {
  double r = std::sqrt(d2);
  for (int i = 0; i < 4 && r * r != d2; ++i) r = r * r < d2 ? std::nextafter(r, 2 * r + 1) : std::nextafter(r, 0.0);
  return r;
}

/// Whether p holds each of 0 .. n - 1 exactly once.
inline bool is_permutation_of_n(const std::vector<std::uint32_t>& p, std::size_t n) {
  if (p.size() != n) return false;
  std::vector<bool> seen(n, false);
  for (const std::uint32_t i : p) {
    if (i >= n || seen[i]) return false;
    seen[i] = true;
  }
  return true;
}

}  // namespace sdmesh::test
