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

// ---------------------------------------------------------------------------
// The surfaces of the paper's section 6, as multipatch models. Points lie on
// parallel circles (or grids on flat faces) at spacing about rho; patches share
// their seam points by index; every loop runs counter-clockwise seen from the
// outward normal, so the stitched surface is consistently oriented outwards.
// Interior points are owned by their patch, curve points by -1; patch p has tag
// p + 1. rho is validated: InputError for rho <= 0, not finite, above the
// generator's largest rho, or a size beyond 2e7 points. O(points) time and memory.

/// A closed torus around the z axis, major radius 2, minor radius 1 (paper Fig. 9,
/// rho 0.35): 8 patches, 4 around the axis times 2 (upper and lower half, seams on
/// the outer and inner equator). Every curve is a seam used twice. About
/// 79 / rho^2 points; rho in (0, 1].
Model generate_torus(double rho);

/// A cylinder of radius 1 from z = 0 to z = 2, open at the bottom (free boundary),
/// closed at the top by a spherical cap of radius 1.25 bulging up to z = 2.5 whose
/// rim is the cylinder's top circle (paper Fig. 11, rho 0.09). Patches 0..2: the
/// cylinder in 120-degree sectors; patch 3: the cap. About 16.5 / rho^2 points;
/// rho in (0, 0.5].
Model generate_cylinder_sphere(double rho);

/// A closed solid: the box [-1.25, 1.25] x [-1, 1] x [-1, 0] with a cylinder of
/// radius 0.5 standing on its top face up to z = 1, closed by a flat lid (paper
/// Fig. 12, rho 0.15). Patches 0..5: the box faces (top, bottom, front y = -1,
/// back y = 1, left x = -1.25, right x = 1.25), the top face with a circular hole;
/// patches 6..8: the cylinder in 120-degree sectors; patch 9: the lid. Every curve
/// is a seam used twice. About 22 / rho^2 points; rho in (0, 0.25].
Model generate_cylinder_cuboid(double rho);

/// A spherical cap: the unit sphere around the origin up to 60 degrees from the
/// pole (0, 0, 1) (paper Fig. 13), as 3 sectors of 120 degrees that meet at the
/// pole, a curve point on all three seams; the rim is a free boundary. Meshed as a
/// disk it gives 2n - b - 2 triangles (n points, b on the rim). About
/// 3.2 / rho^2 points (rows at most rho apart, points along a row slightly more,
/// so the density stays 1 / rho^2 however the row count rounds); rho in (0, 0.5].
Model generate_sphere_cap(double rho);

/// The rho for which generate_sphere_cap() gives about n_triangles triangles
/// (2n - b - 2, within a few percent), found by bisection on the exact point count
/// (no model is built). Throws InputError unless n_triangles is finite and between
/// the count at rho = 0.5 (33) and 4e7.
double sphere_cap_rho_for_triangles(double n_triangles);

/// The triangle count of the paper's Fig. 13, the default for the sphere cap.
inline constexpr double kSphereCapTriangles = 10279;

}  // namespace sdmesh
