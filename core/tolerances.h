#pragma once
/// Every tolerance of the library, once, with the reason for its value; and the
/// parameters the plane and the surface fronts share. Where a sign decides
/// topology the exact predicates (core/predicates.h) decide it, not these: they
/// widen searches so that rounding never hides a candidate (the candidates are
/// then tested exactly or by the acceptance tests), keep divisions away from zero,
/// and set the certificate's thresholds. Changing one may change outputs:
/// scripts/guard.sh says which.
#include <limits>

namespace sdmesh::detail {

// Searches: they may return more, never less.

/// Relative inflation of the meshers' candidate disk (Definition 3's D_r) and
/// ball (Theorem 6): a distance rounds by a few units in the last place; 1e-6 is
/// far above that and far below any spacing ratio a cloud has.
inline constexpr double kQueryInflation = 1e-6;
/// Absolute slack of a query radius, per unit of the largest coordinate
/// magnitude (16 units in the last place): a point on the disk is not lost to
/// the rounding of coordinates far from the origin (a lattice at 10^6).
inline constexpr double kRadiusUlps = 16 * std::numeric_limits<double>::epsilon();
/// Relative widening of a grid query's box and of its stopping distance
/// (core/point_grid.h, core/plane_grid.h): a coordinate's cell is computed in
/// floating point; 1e-9 of the coordinates' magnitude is far above its rounding.
inline constexpr double kGridSlack = 1e-9;
/// A floor for divisors and cell sizes that may be zero (coincident points, a
/// degenerate segment): positive, and below any length a double can tell apart
/// from zero in a cloud.
inline constexpr double kNoZero = 1e-300;
/// The smallest grid cell, relative to the patch's diameter: however short the
/// loop segments, a grid has at most about 10^6 cells across.
inline constexpr double kMinCell = 1e-6;

// Floating-point filters in front of exact predicates.

/// Error bound, per unit of the summed magnitudes, of a rounded 2 x 2
/// determinant or a sum of two rounded products (twice the bound orient2d
/// uses): beyond it the rounded sign is certain, within it the exact predicate
/// or the safe answer decides.
inline constexpr double kFilterUlps = 8 * std::numeric_limits<double>::epsilon();

// The surface mesher's floating-point acceptance tests (docs/algorithm3.md).

/// A point this close to a new triangle's edge, relative to the triangle's size,
/// counts as on it: far above the rounding of the projection into the
/// triangle's plane (three collinear loop points once read as "just outside"),
/// far below any real distance.
inline constexpr double kEdgeMargin = 1e-12;
/// A point is strictly inside a sphere only by this share of its squared radius:
/// co-spherical ties, the normal case on lattices, are not "inside" after the
/// circumsphere's rounding (about 1e-15 relative).
inline constexpr double kSphereMargin = 1e-12;
/// A candidate whose cross product with the segment is shorter than this times
/// |AB|^2 (a sine under 1e-9) is collinear with it and gives no normal.
inline constexpr double kCollinearSine = 1e-9;

// The certificate (validate()), shared with the mesher where it must agree.

/// cos 150 degrees: neighbouring triangles whose normals are further apart fold
/// (two triangles nearly on top of each other). The surface mesher refuses such
/// a triangle with the same bound, so it never builds what validate() refuses.
inline constexpr double kFoldCos = -0.8660254037844386;
/// cos 120 degrees: a sharp edge (reported, not a failure).
inline constexpr double kSharpCos = -0.5;
/// The mesh's area and the domain's agree to this share of the larger: a sum of
/// 10^7 triangle areas rounds by under 1e-12 of it; a lost triangle of a
/// 10^8-triangle mesh still shows.
inline constexpr double kAreaMatch = 1e-9;
/// Orientation: two sides of a connected part whose areas differ by less than
/// this share of their sum tie (congruent patches sum with other rounding), so
/// the tie rule, not the rounding, decides.
inline constexpr double kAreaTie = 1e-9;

// Parameters of both fronts (the same in the plane and on the surface).

/// Definition 3's r and Algorithm 3's R at the first try, in units of |AB| (the
/// paper: a multiple of |AB|). Smaller disks return fewer points; most Delaunay
/// circles fit.
inline constexpr double kInitialRadius = 0.8;
/// Doublings of the disk or ball in one front step before it takes every point
/// of the patch (a segment 2^-60 of the patch or shorter); bounds the step.
inline constexpr int kMaxRadiusGrowths = 60;

}  // namespace sdmesh::detail
