#pragma once
/// A k-nearest-points query handed to the surface mesher's cold parts (the loop
/// normals, the refill of lost points), which run once a patch or less and so may
/// take it through std::function; the front's own queries stay inline.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

#include "core/vec3.h"

namespace sdmesh::detail {

/// Fills out with the k points nearest centre, nearest first (ties by index), not
/// counting those ignored(q) is true for; fewer when there are fewer.
using NearestPoints = std::function<void(const Vec3& centre, std::size_t k, std::vector<std::uint32_t>& out,
                                         const std::function<bool(std::uint32_t)>& ignored)>;

/// Appends to out every point closer than radius to centre (a superset where
/// rounding decides), in no particular order.
using PointsWithin = std::function<void(const Vec3& centre, double radius, std::vector<std::uint32_t>& out)>;

}  // namespace sdmesh::detail
