#pragma once
/// validate()'s proof that a mesh meets itself nowhere, without testing pairs of
/// triangles: a projection onto a coordinate plane that is one-to-one on the mesh
/// (docs/algorithm3.md, "Checks"). Where the proof does not go through (a closed
/// shell, a surface that folds over in every axis plane, a broken mesh) validate()
/// tests the pairs as before; the proof only ever stands in for a zero.
///
/// The argument. Let f be the projection of the mesh M (its triangles glued along
/// shared vertex indices) onto the plane. If
///  1. every triangle turns counter-clockwise in the plane (exact orient2d > 0),
///  2. every edge has one triangle or two running it opposite ways (validate()
///     counts the others), so that the boundary of the sum of the triangles is the
///     cycle G of the free edges (those with one triangle),
///  3. G's projection is a set of disjoint simple closed curves, and their winding
///     number is 0 or 1 everywhere off them (free_curves_bound_once()),
/// then a point q of the plane off the projected edges lies in as many triangles
/// as G winds round it (each triangle's indicator is its boundary's winding number;
/// interior edges cancel; every triangle counts +1 by 1): in one at most. A point
/// x inside M (off G) has a neighbourhood whose image covers a disc round f(x)
/// (the triangles on an inner edge lie on its two sides by 1 and 2; those round an
/// inner vertex wind round it at least once), and a point on G one whose image
/// holds open sets as close to f(x) as one likes. So two points x != y with f(x) =
/// f(y) would give points off the edges covered twice, unless both lie on G, where
/// 3 forbids it. f is one-to-one on M: two triangles share only the vertices and
/// the edge they share as triangles of M, none meets another where it should not,
/// none is degenerate, and no two used vertices coincide.
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/predicates.h"
#include "core/vec3.h"

namespace sdmesh::detail {

/// The projection (p[ix], p[iy]) onto a coordinate plane (indices 0, 1, 2 for x, y, z).
struct AxisProjection {
  int ix = 0, iy = 1;
  static double coord(const Vec3& p, int k) { return k == 0 ? p.x : k == 1 ? p.y : p.z; }
  Vec2 operator()(const Vec3& p) const { return {coord(p, ix), coord(p, iy)}; }
  /// The same plane seen from its other side: every orientation flips.
  AxisProjection mirrored() const { return {iy, ix}; }
};

/// The coordinate plane across which the triangles (an even sample of up to 4096)
/// have the largest summed area vector, in cyclic order (drop x: (y, z); drop y:
/// (z, x); drop z: (x, y)), so that a triangle turns counter-clockwise in it when
/// its normal has a positive component along the dropped axis. Deterministic.
AxisProjection dominant_projection(const Vec3* points, const std::vector<std::array<std::uint32_t, 3>>& triangles);

/// Condition 3: the free edges, each (from, to) as its triangle runs it, link up
/// into closed curves (each vertex starts one edge and ends one), no two edges
/// that do not follow each other share a point in projection, and each curve's
/// winding number round the other curves' points leaves 1 just inside and 0 just
/// outside it (counter-clockwise curves wound 0 times by the others, clockwise
/// ones once). Exact. False as well (the caller then tests the pairs) where the
/// check would cost more than O(edges) on its grid or there are over 256 curves.
bool free_curves_bound_once(const std::vector<std::array<std::uint32_t, 2>>& free_edges, const Vec3* points,
                            const AxisProjection& proj);

}  // namespace sdmesh::detail
