#pragma once
/// A small 3D vector for the surface mesher (Eigen stays out of the hot loop's
/// headers; these few operations are all it needs).
#include <cmath>

#include "core/tolerances.h"

namespace sdmesh::detail {

/// A point or vector in 3D.
struct Vec3 {
  double x = 0, y = 0, z = 0;
};

inline Vec3 operator+(const Vec3& a, const Vec3& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline Vec3 operator-(const Vec3& a, const Vec3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline Vec3 operator*(double s, const Vec3& a) { return {s * a.x, s * a.y, s * a.z}; }
inline double dot(const Vec3& a, const Vec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline double norm(const Vec3& a) { return std::sqrt(dot(a, a)); }
/// a / |a|, or the zero vector for a zero vector.
inline Vec3 normalized(const Vec3& a) {
  const double n = norm(a);
  return n > 0 ? (1.0 / n) * a : Vec3{};
}

/// The sphere through a, b, c centred in their plane, relative to a (exact enough
/// wherever the model sits: a point 1e6 from the origin loses nothing): its centre
/// is a + off, its squared radius radius2. False for a degenerate triangle.
inline bool plane_circumsphere(const Vec3& a, const Vec3& b, const Vec3& c, Vec3& off,
                               double& radius2) {
  const Vec3 ab = b - a, ac = c - a, n = cross(ab, ac);
  const double n2 = dot(n, n);
  if (!(n2 > 0)) return false;
  off = (1.0 / (2 * n2)) * (dot(ac, ac) * cross(n, ab) + dot(ab, ab) * cross(ac, n));
  radius2 = dot(off, off);
  return true;
}

/// Whether q lies strictly inside the sphere a + off, radius2 (plane_circumsphere),
/// with a relative margin so that co-spherical ties (the normal case on lattices)
/// are not "inside". Differences are taken from a, never from the far origin.
inline bool strictly_inside_sphere(const Vec3& a, const Vec3& off, double radius2, const Vec3& q) {
  const Vec3 d = (q - a) - off;
  return dot(d, d) < radius2 * (1 - kSphereMargin);
}

/// Definition 4 d)'s test: whether q lies strictly inside the sphere through a, b, c
/// centred in their plane; false for a degenerate triangle.
inline bool sphere_holds(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& q) {
  Vec3 off;
  double radius2;
  return plane_circumsphere(a, b, c, off, radius2) && strictly_inside_sphere(a, off, radius2, q);
}

/// Whether two triangles with normals n and m (of any length) fold against each
/// other: the normals more than 150 degrees apart (kFoldCos, as validate() counts).
inline bool normals_fold(const Vec3& n, const Vec3& m) {
  const double d = dot(n, m);
  return d < 0 && d * d > kFoldCos * kFoldCos * dot(n, n) * dot(m, m);
}

}  // namespace sdmesh::detail
