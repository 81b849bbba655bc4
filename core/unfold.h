#pragma once
/// A patch folded back on itself once (docs/algorithm3.md, Recovery 7): its points
/// mapped into the plane as if the patch were flattened out around the fold, for
/// Algorithm 2 to mesh there (fill_mapped(), core/front_recovery.h), and the
/// descent of flips that removes the folds its crest leaves.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/edge_map.h"
#include "core/predicates.h"
#include "core/surface_mesher.h"
#include "core/vec3.h"

namespace sdmesh::detail {

/// The unfolding of problem's points (map, indexed like problem.points), or false
/// and why: a patch that is not one loop, has all points on one side of its
/// layers' mid-plane, or whose loop does not cross that plane exactly twice.
/// O(n).
bool unfold(const SurfaceProblem& problem, std::vector<Vec2>& map, std::string& why);

/// Flips edges of triangles (indices into pts; consistently oriented, the loop
/// segments in constraints as edge_key(min, max)) where the flip is valid in map
/// and lowers the count of folds (normals over 150 degrees apart) plus Definition
/// 4 d) violations; returns the flips, and in left the folds that stay.
std::size_t mend_folds(const std::vector<Vec3>& pts, const std::vector<Vec2>& map, const EdgeMap& constraints,
                       std::vector<std::array<std::uint32_t, 3>>& triangles, std::size_t& left);

}  // namespace sdmesh::detail
