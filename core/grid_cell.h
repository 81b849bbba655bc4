#pragma once
/// The cell of a uniform grid that a coordinate falls in: the plane grids' (point
/// grid, plane_grid.h; the plane front's segment grid, segment_grid.h) and the
/// hashed cubes of the 3D grids (point grid, point_grid.h; the surface front's
/// segment grid).
#include <cstdint>
#include <vector>

namespace sdmesh::detail {

/// Cell index of a coordinate already scaled to cell units, t = (x - origin) / cell,
/// clamped to [0, n - 1] (a coordinate outside the grid lands in its border cell).
inline int clamped_cell(double t, int n) {
  return t < 0 ? 0 : (t < n ? static_cast<int>(t) : n - 1);
}

/// The largest cube coordinate of a hashed 3D grid: three fit in a 63-bit key.
inline constexpr std::uint64_t kMaxCube = 2000000;

/// Cube coordinate of a coordinate in cell units, t = (x - origin) / cell, clamped
/// to [0, kMaxCube] (the grid has no fixed extent; far cubes share the last one).
inline std::uint64_t cube_coord(double t) {
  return t < 0 ? 0 : (t < 2e6 ? static_cast<std::uint64_t>(static_cast<std::int64_t>(t)) : kMaxCube);
}

/// The hash key of cube (x, y, z): 21 bits each.
inline std::uint64_t pack_cube(std::uint64_t x, std::uint64_t y, std::uint64_t z) {
  return (x << 42) | (y << 21) | z;
}

/// The cubes of a box (cube coordinates, inclusive on each axis): the 3D grids'
/// queries and the surface front's segments walk them.
struct CubeRange {
  std::uint64_t x0, x1, y0, y1, z0, z1;
  /// How many (as a double: it may not fit an integer).
  double count() const {
    return static_cast<double>(x1 - x0 + 1) * static_cast<double>(y1 - y0 + 1) * static_cast<double>(z1 - z0 + 1);
  }
  /// Calls f(pack_cube(x, y, z)) for every cube, x slowest.
  template <class F>
  [[gnu::always_inline]] void for_each(F&& f) const {
    for (std::uint64_t x = x0; x <= x1; ++x)
      for (std::uint64_t y = y0; y <= y1; ++y)
        for (std::uint64_t z = z0; z <= z1; ++z) f(pack_cube(x, y, z));
  }
};

/// A slot of a pool with a free list: the last one freed, or when none, a new one
/// that grow() appends and returns the index of.
template <class Grow>
inline std::uint32_t reuse_or_grow(std::vector<std::uint32_t>& free, Grow&& grow) {
  if (free.empty()) return grow();
  const std::uint32_t slot = free.back();
  free.pop_back();
  return slot;
}

}  // namespace sdmesh::detail
