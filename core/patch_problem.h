#pragma once
/// What both meshers take and count: a patch in local indices (its points, and its
/// loops over them, closing point not repeated; points on no loop are interior
/// points), and the counters every front run keeps.
#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace sdmesh::detail {

template <class Point>
struct PatchProblem {
  std::vector<Point> points;
  std::vector<std::vector<std::uint32_t>> loops;
  /// Segments inside the domain that the mesh must contain as edges (constraints:
  /// open or closed chains, meeting at points of any degree); the front runs along
  /// both sides of each (on a surface: walls the front reaches and then runs along).
  std::vector<std::array<std::uint32_t, 2>> constraints;
};

/// How far a walk's ball queries reach along one coordinate axis (core/patch_split.h:
/// the walk runs on a band of the patch's points and must not query outside it).
struct QueryExtent {
  int axis = 0;
  double lo = 1e308, hi = -1e308;
  void add(double centre, double radius) {
    lo = std::min(lo, centre - radius);
    hi = std::max(hi, centre + radius);
  }
};

/// A half-edge without a twin in the twins a front hands over (mesh_plane(),
/// mesh_surface(); per half-edge 3 f + k, triangle f's corner k to corner k + 1).
inline constexpr std::uint32_t kNoTwin = ~std::uint32_t{0};

/// Counters of one front run, for reports and tests.
struct FrontStats {
  std::size_t n_steps = 0;           ///< front steps (segments taken from the front)
  std::size_t n_singular = 0;        ///< steps whose minimal class had several points
  std::size_t n_rejected = 0;        ///< candidates refused by the acceptance tests
  std::size_t n_radius_growths = 0;  ///< times the search radius was doubled
};

}  // namespace sdmesh::detail
