#pragma once
/// What the surface mesher does where Algorithm 3's front stalls (docs/algorithm3.md,
/// "Recovery"): the unmeshed regions bounded by what is left of the front are
/// projected onto a best-fit plane each and, where the projection is one-to-one,
/// meshed by Algorithm 2 there (exact predicates, every point used, the front's
/// segments kept as constraints).
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/nearest_points.h"
#include "core/predicates.h"
#include "core/vec3.h"

namespace sdmesh::detail {

/// A stalled front: directed segments (the unmeshed side on their left seen from
/// the surface normal), each with that normal, and the points no segment reached.
struct StalledFront {
  std::vector<std::array<std::uint32_t, 2>> segments;
  std::vector<Vec3> normals;  ///< per segment
  std::vector<std::uint32_t> unreached;
  /// Segments of curves embedded in the patch that no triangle touches yet (both
  /// ends among the points of one region): the fill keeps each as an edge.
  std::vector<std::array<std::uint32_t, 2>> constraints;
};

/// The fill of a stalled front.
struct FrontFill {
  /// Counter-clockwise seen from the surface normal; every segment of the front is
  /// an edge of exactly one of them, run the segment's way.
  std::vector<std::array<std::uint32_t, 3>> triangles;
  std::size_t n_regions = 0;  ///< regions filled
  std::size_t n_points = 0;   ///< points of those regions (front and unreached)
  std::string failure;        ///< empty on success: why a region could not be filled
};

/// The unit eigenvector of the smallest eigenvalue of a symmetric 3 x 3 matrix (a
/// covariance: the normal of the best-fit plane). Eigen's SelfAdjointEigenSolver.
Vec3 smallest_eigenvector(const double m[3][3]);

/// Fills every region of the stalled front, or none: on failure `failure` says
/// which region and why, and `triangles` is empty. O(m log m) for m = front
/// segments + unreached points (the segment-crossing test uses a grid).
/// With whole_patch, the segments are a patch's loops and the points its interior
/// points: one region, the plane turned by the loops' vector area (the normals are
/// not used).
FrontFill fill_stalled_front(const std::vector<Vec3>& points, const StalledFront& front,
                             bool whole_patch = false);

/// Fills a whole patch (front.segments its loops, front.unreached its interior
/// points) through a given map of every point into the plane (an unfolding of a
/// folded patch): the same one-to-one checks and Algorithm 2 as above, the map
/// mirrored first where the loops turn clockwise in it. map is indexed by point.
FrontFill fill_mapped(const std::vector<Vec2>& map, const StalledFront& front);

/// Where a front closed over points it never reached (`lost`; noise can put a point
/// just outside every band test): the triangles at each lost point's nearest meshed
/// points (12, then 32 of them) are taken out and the hole, with the lost points
/// and any meshed point all of whose triangles went inside, filled like a stalled
/// front. meshed: per point, whether the front reached it. On success the removed
/// triangles are gone from `triangles` and the fill is returned (its triangles for
/// the caller to add); else a fill whose failure says so, triangles unchanged.
/// walls: the patch's embedded segments; those inside the hole stay edges.
FrontFill refill_lost_points(const std::vector<Vec3>& points, const std::vector<std::uint32_t>& lost,
                             const std::vector<std::uint8_t>& meshed, const NearestPoints& nearest,
                             const std::vector<std::array<std::uint32_t, 2>>& walls,
                             std::vector<std::array<std::uint32_t, 3>>& triangles);

}  // namespace sdmesh::detail
