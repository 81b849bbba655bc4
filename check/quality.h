#pragma once
/// Per-triangle quality measures shared by mesh() reports and validate().
#include <array>
#include <cstdint>
#include <vector>

#include "core/predicates.h"

namespace sdmesh::detail {

/// Smallest angle (degrees) over the triangles; 0 for none.
double min_angle_deg(const std::vector<Vec2>& points,
                     const std::vector<std::array<std::uint32_t, 3>>& triangles);

/// Interior edges (shared by two triangles) where the opposite point of one lies
/// strictly inside the other's circumcircle, by the exact incircle test.
std::size_t count_delaunay_violations(const std::vector<Vec2>& points,
                                      const std::vector<std::array<std::uint32_t, 3>>& triangles);

}  // namespace sdmesh::detail
