#pragma once
/// The faces of a planar straight-line graph (Triangle's .poly segments where loops
/// meet at vertices): around each vertex its segments in counter-clockwise order,
/// decided exactly (the half-plane of each direction, then orient2d), and every
/// boundary cycle traced with its face on the left. Positive cycles bound faces;
/// negative ones are the outer boundaries of the graph's connected components.
/// The cycles are given as loops of curves: the graph's chains, the runs between
/// vertices where other than two segments meet (a component without such a vertex
/// is one closed chain).
#include <array>
#include <cstdint>
#include <vector>

#include <sdmesh/model.h>

namespace sdmesh::detail {

struct PlanarCycle {
  Loop loop;                           ///< over PlanarFaces::chains, face on the left
  std::vector<std::uint32_t> points;   ///< the vertices in order, the first repeated at the end
  double signed_area = 0;              ///< > 0: a face; < 0: a component's outer boundary
  std::uint32_t component = 0;         ///< the connected component it belongs to
  std::uint32_t first_segment = 0;     ///< a segment on it (for messages)
};

struct PlanarFaces {
  std::vector<Curve> chains;
  std::vector<std::uint32_t> chain_segment;             ///< per chain: its first segment
  std::vector<std::array<std::uint32_t, 2>> chain_sides;  ///< per chain: the cycles left and right of it
  std::vector<PlanarCycle> cycles;
};

/// Precondition: every vertex of a segment ends at least two of them (no open
/// chains), no segment repeats or has zero length. Crossings are not looked for
/// (the plane domain checks them exactly later). O(s log s) for s segments.
PlanarFaces planar_faces(const std::vector<Point3>& points, const std::vector<std::array<std::uint32_t, 2>>& segments);

/// The convex hull of all the points, counter-clockwise, the points on its sides
/// included (no side passes through a point); exact (orient2d), ties by index.
std::vector<std::uint32_t> convex_hull(const std::vector<Point3>& points);

}  // namespace sdmesh::detail
