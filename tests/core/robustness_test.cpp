// Issue 11: Algorithm 3 never gives up on a valid cloud. Every hard-but-valid class
// of generate/hard_clouds.h, over at least 30 seeds per shape and level, must mesh
// (no MeshError), lose no point and pass the whole certificate (manifold, one fan
// per vertex, no intersections, boundaries, Euler characteristic per patch,
// Definition 4 d)). The seed and the parameters are printed on failure.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include <sdmesh/error.h>
#include <sdmesh/mesh.h>
#include <sdmesh/validate.h>

#include "generate/hard_clouds.h"

using namespace sdmesh;
using namespace sdmesh::detail;

namespace {

constexpr std::uint64_t kSeeds = 30;

// Meshes m on one thread; requires success and a certificate with nothing wrong.
MeshResult require_certified(const Model& m) {
  Options options;
  options.threads = 1;
  MeshResult r;
  std::string error;
  try {
    r = mesh(m, options);
  } catch (const Error& e) {
    error = e.what();
  }
  CAPTURE(error);
  REQUIRE(error.empty());
  const ValidationReport v = validate(m, r);
  const std::string first = v.messages.empty() ? "" : v.messages.front();
  CAPTURE(v.n_lost_points, v.n_nonmanifold_edges, v.n_nonmanifold_vertices, v.n_open_interior_edges,
          v.n_missing_boundary, v.n_intersections, v.n_bad_euler, v.n_degenerate, v.n_folds,
          v.n_delaunay_violations, first);
  REQUIRE(v.n_lost_points == 0);
  REQUIRE(v.ok());
  return r;
}

std::size_t recovered(const MeshResult& r) {
  std::size_t n = 0;
  for (const PatchReport& p : r.patches) n += p.n_recovered_regions;
  return n;
}

}  // namespace

TEST_CASE("robustness: the paper's surfaces with off-surface noise up to half the spacing", "[surface][robust]") {
  for (const char* shape : {"torus", "sphere-cap", "cylinder-sphere", "cylinder-cuboid"}) {
    const std::string name = shape;
    const double rho = name == "torus" ? 0.35 : (name == "sphere-cap" ? 0.1 : (name == "cylinder-sphere" ? 0.09 : 0.15));
    for (double amplitude : {0.25, 0.5}) {
      for (double tangential : {0.0, 0.3}) {
        for (std::uint64_t seed = 1; seed <= kSeeds; ++seed) {
          CAPTURE(name, amplitude, tangential, seed);
          require_certified(noisy_paper_surface(name, rho, amplitude, tangential, seed));
        }
      }
    }
  }
}

TEST_CASE("robustness: lifted and tilted polygons without interior points (Theorem 5)", "[surface][robust]") {
  for (int n : {330, 400, 1000}) {
    CAPTURE(n);
    // Every point on one circle: the region is filled whole, and a triangulation of
    // a convex polygon has n - 2 triangles.
    REQUIRE(require_certified(lifted_polygon(n, 0.5, 0, false, 0)).triangles.size() == static_cast<std::size_t>(n - 2));
    REQUIRE(require_certified(lifted_polygon(n, 0.5, 0.7, false, 0)).triangles.size() == static_cast<std::size_t>(n - 2));
  }
  for (std::uint64_t seed = 1; seed <= kSeeds; ++seed) {
    CAPTURE(seed);
    const int n = 300 + static_cast<int>(seed * 97 % 300);
    REQUIRE(require_certified(lifted_polygon(n, 0.3, 1.1, true, seed)).triangles.size() == static_cast<std::size_t>(n - 2));
  }
}

TEST_CASE("robustness: a 3000-gon lifted off the plane", "[surface][robust][slow]") {
  // Every point on one circle: Algorithm 2's exact incircle tests decide every tie
  // (about 5 s here, most of it in the exact stages).
  REQUIRE(require_certified(lifted_polygon(3000, 0.5, 0.2, false, 0)).triangles.size() == 2998);
}

TEST_CASE("robustness: height fields down to a wavelength of 3 spacings", "[surface][robust]") {
  for (double wavelength : {8.0, 5.0, 4.0, 3.0}) {
    for (double jitter : {0.0, 0.3}) {
      for (std::uint64_t seed = 1; seed <= (jitter > 0 ? kSeeds : 1); ++seed) {
        CAPTURE(wavelength, jitter, seed);
        const MeshResult r = require_certified(height_field(20, wavelength, jitter, seed));
        REQUIRE(r.triangles.size() == 2 * 20 * 20);  // 441 points, 80 on the rim: 2n - b - 2
      }
    }
  }
}

TEST_CASE("robustness: saddles up to k = 20 at spacing 0.1", "[surface][robust]") {
  for (double k : {5.0, 10.0, 20.0}) {
    for (int n : {10, 20}) {
      for (std::uint64_t seed = 1; seed <= kSeeds; ++seed) {
        CAPTURE(k, n, seed);
        require_certified(saddle(k, n, 0.1, seed == 1 ? 0.0 : 0.3, seed));
      }
    }
  }
}

TEST_CASE("robustness: anisotropic 100:1 and graded 1:100 spacing", "[surface][robust]") {
  for (std::uint64_t seed = 1; seed <= kSeeds; ++seed) {
    CAPTURE(seed);
    require_certified(anisotropic_sheet(10, 0.3, seed));
    require_certified(anisotropic_sheet(100, 0.3, seed));
    require_certified(graded_sheet(100, seed));
  }
}

TEST_CASE("robustness: curved strips one to three spacings wide", "[surface][robust]") {
  for (int width : {1, 2, 3}) {
    for (double radius : {0.5, 1.0, 5.0}) {
      for (std::uint64_t seed = 1; seed <= kSeeds; ++seed) {
        CAPTURE(width, radius, seed);
        require_certified(curved_strip(width, radius, 0.3, seed));
      }
    }
  }
}

TEST_CASE("robustness: slot holes bounded by long segments on cylinders of radius 5 to 50", "[surface][robust]") {
  for (double radius : {5.0, 10.0, 20.0, 50.0}) {
    for (std::uint64_t seed = 1; seed <= kSeeds; ++seed) {
      CAPTURE(radius, seed);
      const Model m = slot_on_cylinder(radius, seed);
      const MeshResult r = require_certified(m);
      REQUIRE(validate(m, r).euler_characteristic == 0);  // an annulus
    }
  }
}

TEST_CASE("robustness: a patch folded back on itself", "[surface][robust]") {
  // Layers one and two spacings apart mesh on every seed; half a spacing apart
  // (closer than the spacing, so only the unfolding of docs/algorithm3.md, Folds,
  // meshes them) on the regular grid and on at least 28 of 30 jittered seeds. The
  // others fail with a MeshError: a mesh that fails the certificate is never
  // handed back. Below half a spacing the edges along the crest fold over 150
  // degrees whatever the triangulation (docs/algorithm3.md, Known limits).
  for (double gap : {2.0, 1.0}) {
    for (double jitter : {0.0, 0.1, 0.2}) {
      for (std::uint64_t seed = 1; seed <= (jitter > 0 ? kSeeds : 1); ++seed) {
        CAPTURE(gap, jitter, seed);
        require_certified(folded_sheet(gap, jitter, seed));
      }
    }
  }
  // Turned, scaled and moved far from the origin: the same.
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    CAPTURE(seed);
    Model m = seed == 1 ? folded_sheet(0.5, 0, 1) : folded_sheet(1.0, 0.2, seed);
    const double c = std::cos(0.7), s = std::sin(0.7), c2 = std::cos(1.9), s2 = std::sin(1.9);
    for (auto& p : m.points) {
      const double x = c * p.x - s * p.y, y = s * p.x + c * p.y, z = p.z;
      p = {3e3 * x + 1e5, 3e3 * (c2 * y - s2 * z) - 2e5, 3e3 * (s2 * y + c2 * z) + 7e4};
    }
    require_certified(m);
  }
  const MeshResult regular = require_certified(folded_sheet(0.5, 0, 1));
  REQUIRE(recovered(regular) == 1);
  REQUIRE(regular.patches[0].n_recovered_points == folded_sheet(0.5, 0, 1).points.size());
  Options options;
  options.threads = 1;
  int certified = 0;
  for (std::uint64_t seed = 1; seed <= kSeeds; ++seed) {
    CAPTURE(seed);
    const Model m = folded_sheet(0.5, 0.2, seed);
    MeshResult r;
    try {
      r = mesh(m, options);
    } catch (const MeshError&) {
      continue;
    }
    REQUIRE(validate(m, r).ok());
    ++certified;
  }
  REQUIRE(certified >= 28);
}

TEST_CASE("robustness: the recovery reports what it did", "[surface][robust]") {
  // A 1000-gon without interior points stalls the front (its only triangles have
  // the polygon's circumcircle); the recovery fills it whole and says so.
  Options options;
  options.threads = 1;
  const MeshResult polygon = mesh(lifted_polygon(1000, 0.5, 0.3, false, 0), options);
  REQUIRE(recovered(polygon) == 1);
  REQUIRE(polygon.patches[0].n_recovered_points == 1000);
  REQUIRE(polygon.patches[0].n_deferred > 0);
  // A clean cloud departs from nothing.
  const MeshResult clean = mesh(noisy_paper_surface("torus", 0.35, 0, 0, 1), options);
  for (const PatchReport& p : clean.patches) {
    REQUIRE(p.n_recovered_regions == 0);
    REQUIRE(p.n_repair_flips == 0);
    REQUIRE(p.n_deferred == 0);
    REQUIRE(p.n_reach_growths == 0);
  }
}
