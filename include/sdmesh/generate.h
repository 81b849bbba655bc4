#pragma once
/// Built-in input generators (deterministic for a given seed), used by the CLI's
/// `generate` and `demo`, the tests and the benchmarks.
#include <cstdint>

#include <sdmesh/model.h>

namespace sdmesh {

/// A plane domain: an outer polygon (counter-clockwise) with three polygonal holes
/// (clockwise), boundary points at spacing about rho, interior points on a jittered
/// grid of spacing about rho. One patch, tag 1. About 0.985 / rho^2 points; rho is
/// validated (InputError for rho <= 0 or a size beyond 2e7 points).
Model generate_plane_holes(double rho, std::uint64_t seed);

/// A square [0, n*h]^2 lattice of (n+1)^2 points with spacing h, boundary on the
/// square: every four neighbours are co-circular. One patch, tag 1.
Model generate_square_lattice(int n, double h);

/// An equilateral-triangle lattice clipped to a hexagon of side n (spacing h):
/// co-circular sextuples everywhere. One patch, tag 1.
Model generate_hex_lattice(int n, double h);

}  // namespace sdmesh
