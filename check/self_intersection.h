#pragma once
/// Triangles of a mesh that meet where they should not: validate()'s check that
/// the surface does not cross or touch itself (docs/algorithm3.md, "Checks").
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/vec3.h"

namespace sdmesh::detail {

/// What find_self_intersections() found.
struct SelfIntersections {
  std::size_t n_pairs = 0;                               ///< pairs that meet improperly
  std::vector<std::array<std::uint32_t, 2>> examples;    ///< the first few pairs, (lower, higher)
};

/// Whether triangles s and t (point indices into points) meet anywhere but in
/// the vertices or edge they share: two triangles sharing an edge may only meet in
/// it, sharing a vertex only in it, sharing none not at all (closed triangles, so
/// touching counts). Exact (orient3d / orient2d). planar: every point has z == 0,
/// the test then runs in the plane. Precondition: neither triangle is degenerate
/// (is_degenerate_triangle() false).
bool triangles_meet_improperly(const std::vector<Vec3>& points, const std::array<std::uint32_t, 3>& s,
                               const std::array<std::uint32_t, 3>& t, bool planar);

/// True when a, b, c are collinear (exactly): zero area in every axis projection.
bool is_degenerate_triangle(const Vec3& a, const Vec3& b, const Vec3& c);

/// Every pair of non-degenerate triangles that meet improperly
/// (triangles_meet_improperly()), found through a uniform grid over the
/// triangles' bounding boxes (hashed cells, O(T) entries); boxes are compared
/// first, the exact test runs only on overlapping ones. Degenerate triangles are
/// skipped (validate() counts them separately). Expected O(T) time for meshes of
/// roughly even density; serial. Keeps the first max_examples pairs.
SelfIntersections find_self_intersections(const std::vector<Vec3>& points,
                                          const std::vector<std::array<std::uint32_t, 3>>& triangles,
                                          bool planar, std::size_t max_examples = 20);

}  // namespace sdmesh::detail
