#pragma once
/// The cell of a uniform grid that a coordinate falls in, shared by the plane
/// meshers' point grid (plane_grid.h) and front grid (front.h).

namespace sdmesh::detail {

/// Cell index of a coordinate already scaled to cell units, t = (x - origin) / cell,
/// clamped to [0, n - 1] (a coordinate outside the grid lands in its border cell).
inline int clamped_cell(double t, int n) {
  return t < 0 ? 0 : (t < n ? static_cast<int>(t) : n - 1);
}

}  // namespace sdmesh::detail
