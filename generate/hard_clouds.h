#pragma once
/// Hard but valid clouds (issue 11): measured, noisy, strongly curved, anisotropic.
/// Each is a valid model (a triangulation using every point exists: the grid's
/// own, or the generator surface's), deterministic for its seed. Used by the
/// robustness tests (tests/core/robustness_test.cpp) and bench_robustness.
#include <cstdint>
#include <string>

#include <sdmesh/model.h>

namespace sdmesh::detail {

/// A surface of the paper (generate_torus, generate_sphere_cap,
/// generate_cylinder_sphere, generate_cylinder_cuboid at rho) with every point moved along the surface's
/// normal by a uniform amount in [-amplitude/2, amplitude/2] * rho (amplitude is
/// peak to peak, in spacings), and interior points also moved along the surface by
/// up to tangential * rho. shape: "torus", "sphere-cap", "cylinder-sphere" or "cylinder-cuboid".
Model noisy_paper_surface(const std::string& shape, double rho, double amplitude, double tangential,
                          std::uint64_t seed);

/// A convex polygon of n points and no interior point on the unit circle (evenly
/// spaced, or at random angles when irregular), lifted to height z and tilted by
/// tilt radians about the x axis.
Model lifted_polygon(int n, double z, double tilt, bool irregular, std::uint64_t seed);

/// z = h sin(2 pi x / L) sin(2 pi y / L) on an (n+1)^2 grid of spacing h = 1 with
/// L = wavelength spacings; interior points jittered in x, y by up to jitter * h.
Model height_field(int n, double wavelength, double jitter, std::uint64_t seed);

/// The saddle z = k (x^2 - y^2) over [-n h / 2, n h / 2]^2, a grid of spacing h
/// (interior jittered by up to jitter * h).
Model saddle(double k, int n, double h, double jitter, std::uint64_t seed);

/// A gently curved sheet sampled ratio times more densely along x than along y
/// (spacings 1/ratio and 1; 201 x 11 points), interior jittered by up to jitter
/// of the local spacing in each direction.
Model anisotropic_sheet(double ratio, double jitter, std::uint64_t seed);

/// A curved sheet whose spacing along x grows geometrically from 1 to ratio (a
/// graded 1:ratio cloud), 11 rows along y of spacing 1.
Model graded_sheet(double ratio, std::uint64_t seed);

/// A strip `width` spacings wide (1 to 3) and about 3 radius long, bent along an
/// arc of that radius and waved in z; spacing 0.1, interior jittered.
Model curved_strip(int width, double radius, double jitter, std::uint64_t seed);

/// A sector of a cylinder of the given radius (24 x 12 spacings of 1) with a
/// slot-shaped hole whose long sides are 4 loop segments of 3 spacings each, the
/// ends one segment of 2; interior points on a jittered grid, none closer than
/// half a spacing to the slot.
Model slot_on_cylinder(double radius, std::uint64_t seed);

/// A sheet folded back on itself like a hairpin, the two layers gap spacings apart
/// (a half circle joins them), the upper layer shorter (its end lies over the
/// lower layer's middle); 8 spacings wide, interior jittered by up to jitter.
Model folded_sheet(double gap, double jitter, std::uint64_t seed);

}  // namespace sdmesh::detail
