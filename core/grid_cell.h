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
