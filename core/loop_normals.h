#pragma once
/// The normals the surface front starts from on a patch's loops (Section 5, Fig.
/// 6b): at a loop segment AB, n1 = AB x AQ for Q the nearest interior point, made to
/// agree along the loop. Once a patch: per loop segment a few small ball queries
/// (a k-nearest query only on a patch without interior points).
#include <cstdint>
#include <vector>

#include "core/nearest_points.h"
#include "core/unfold.h"
#include "core/vec3.h"

namespace sdmesh::detail {

/// What the normals are computed over: the patch's points, which are on a loop, and
/// the nearest-points query over them. layers: a folded patch's two layers (the
/// other layer's points are no interior points of a segment's side); may be null.
struct LoopNormalInput {
  const std::vector<Vec3>& points;
  const std::vector<std::uint8_t>& on_loop;
  bool has_interior = false;
  const Layers* layers = nullptr;
  NearestPoints nearest;
  PointsWithin within;
};

/// Per segment loop[i] -> loop[i + 1] (cyclic), its unit normal.
std::vector<Vec3> loop_normals(const LoopNormalInput& in, const std::vector<std::uint32_t>& loop);

}  // namespace sdmesh::detail
