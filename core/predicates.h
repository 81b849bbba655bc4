#pragma once
/// Exact geometric predicates on doubles (robustness: a fast floating-point
/// filter, then exact expansion arithmetic, then big-integer arithmetic when
/// exponents are too far apart for expansions). Exact for every finite input.
#include <cmath>

#include "core/tolerances.h"
#include "core/vec3.h"

namespace sdmesh::detail {

/// A point of the plane.
struct Vec2 {
  double x = 0, y = 0;
};

/// Sign of det[b-a, c-a]: +1 when a, b, c turn counter-clockwise, -1 clockwise, 0 collinear.
int orient2d(const Vec2& a, const Vec2& b, const Vec2& c);

/// orient2d with its floating-point stage inline, for the hot loops: the sign of the
/// rounded determinant where it is certain (twice the error bound that orient2d
/// itself uses), else orient2d; so always the exact sign.
inline int orient2d_inline(const Vec2& a, const Vec2& b, const Vec2& c) {
  const double left = (b.x - a.x) * (c.y - a.y);
  const double right = (b.y - a.y) * (c.x - a.x);
  const double det = left - right;
  const double bound = kFilterUlps * (std::abs(left) + std::abs(right)) + 0x1p-1000;
  if (det > bound) return 1;
  if (-det > bound) return -1;
  // Both products exactly zero (a difference of doubles is 0 only for equal ones):
  // a corner repeated, or collinear along an axis. Common in the certificate's
  // tests of triangles that share corners; exact without the slow stages.
  const bool left_zero = b.x == a.x || c.y == a.y, right_zero = b.y == a.y || c.x == a.x;
  if (left_zero && right_zero) return 0;
  return orient2d(a, b, c);
}

/// Sign of the incircle determinant: +1 when d lies strictly inside the circle
/// through a, b, c (given counter-clockwise), -1 strictly outside, 0 on it.
/// For clockwise a, b, c the sign is reversed.
int incircle(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d);

/// Sign of det[a-d, b-d, c-d]: +1 when d lies below the plane through a, b, c
/// (the side their normal (b-a) x (c-a) points away from), -1 above, 0 coplanar.
int orient3d(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d);

/// Sign of the cross product (b-a) x (d-c), exact.
int cross_sign(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d);

/// Sign of the dot product (b-a) . (d-c), exact.
int dot_sign(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d);

namespace exact {
/// orient2d without the floating-point filter (exact stages only), for tests and benchmarks.
int orient2d(const Vec2& a, const Vec2& b, const Vec2& c);
/// incircle without the floating-point filter (exact stages only), for tests and benchmarks.
int incircle(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d);
/// cross_sign without the floating-point filter (exact stages only), for tests and benchmarks.
int cross_sign(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d);
/// dot_sign without the floating-point filter (exact stages only), for tests and benchmarks.
int dot_sign(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d);
/// orient3d without the floating-point filter (exact stages only), for tests and benchmarks.
int orient3d(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d);
}  // namespace exact

namespace reference {
/// Slow big-integer evaluation of the same determinants, for tests and for the
/// out-of-range fallback. Exact for every finite input.
int orient2d(const Vec2& a, const Vec2& b, const Vec2& c);
int incircle(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d);
int cross_sign(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d);
int dot_sign(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d);
int orient3d(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d);
}  // namespace reference

}  // namespace sdmesh::detail
