// Algorithm 3 on surfaces: Theorem 5 (on a plane it gives Algorithm 2's triangles)
// and the properties every surface result must have.
#include <catch2/catch.hpp>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <set>

#include <sdmesh/error.h>
#include <sdmesh/generate.h>
#include <sdmesh/mesh.h>
#include <sdmesh/validate.h>

#include "test_models.h"
#include "core/surface_mesher.h"
#include "patches/prepared_model.h"
#include "patches/surface_domain.h"

using namespace sdmesh;

namespace {

std::set<std::array<std::uint32_t, 3>> canonical(const MeshResult& r) {
  std::set<std::array<std::uint32_t, 3>> s;
  for (auto t : r.triangles) {
    std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
    s.insert(t);
  }
  return s;
}

// Rotates by angles (a, b, c) about x, y, z, then translates.
Model rigid_motion(Model m, double a, double b, double c, Point3 shift) {
  for (auto& p : m.points) {
    double x = p.x, y = p.y * std::cos(a) - p.z * std::sin(a), z = p.y * std::sin(a) + p.z * std::cos(a);
    double x2 = x * std::cos(b) + z * std::sin(b), z2 = -x * std::sin(b) + z * std::cos(b);
    double x3 = x2 * std::cos(c) - y * std::sin(c), y3 = x2 * std::sin(c) + y * std::cos(c);
    p = {x3 + shift.x, y3 + shift.y, z2 + shift.z};
  }
  return m;
}

void require_surface_ok(const Model& m, const MeshResult& r, long euler) {
  const ValidationReport v = validate(m, r);
  const std::string first = v.messages.empty() ? "" : v.messages.front();
  CAPTURE(v.n_lost_points, v.n_nonmanifold_edges, v.n_open_interior_edges, v.n_missing_boundary,
          v.n_degenerate, v.n_folds, v.n_delaunay_violations, v.euler_characteristic, first);
  REQUIRE(v.ok());
  REQUIRE(v.euler_characteristic == euler);
}

}  // namespace

TEST_CASE("Theorem 5: on a plane in general position Algorithm 3 gives Algorithm 2's triangles",
          "[surface]") {
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    CAPTURE(seed);
    const Model plane = test::random_domain(seed * 7 + 3, 50 + static_cast<int>(seed * 37 % 400), 0.0, 0.02);
    const MeshResult r2 = mesh(plane);
    const Model moved = rigid_motion(plane, 0.3 + 0.1 * seed, -0.7 + 0.05 * seed, 1.1, {3, -2, 5});
    const MeshResult r3 = mesh(moved);
    CAPTURE(r3.patches[0].n_recovered_regions, r3.patches[0].n_repair_flips, r3.patches[0].n_deferred,
            r3.patches[0].n_reach_growths);
    require_surface_ok(moved, r3, 1 - static_cast<long>(plane.patches[0].loops.size() - 1));
    REQUIRE(canonical(r2) == canonical(r3));
  }
}

TEST_CASE("spherical caps on parallel circles (co-circular everywhere)", "[surface][degenerate]") {
  // Points on parallel circles of a unit sphere, rim a free boundary: the paper's
  // own kind of cloud, where four or more points share a circle everywhere.
  for (double rho : {0.2, 0.05}) {
    for (double theta_max : {0.5, 1.5707963267948966, 2.6, 3.05}) {
      CAPTURE(rho, theta_max);
      std::vector<test::XY> none;
      Model m;
      const int nb = std::max(6, static_cast<int>(std::lround(2 * M_PI * std::sin(theta_max) / rho)));
      Curve rim;
      for (int i = 0; i < nb; ++i) {
        const double a = 2 * M_PI * i / nb;
        m.points.push_back({std::sin(theta_max) * std::cos(a), std::sin(theta_max) * std::sin(a),
                            std::cos(theta_max)});
        m.owner.push_back(-1);
        rim.points.push_back(static_cast<std::uint32_t>(i));
      }
      rim.points.push_back(0);
      const int rings = std::max(1, static_cast<int>(std::lround(theta_max / rho)));
      for (int k = 1; k < rings; ++k) {
        const double th = theta_max * k / rings;
        const int n = std::max(1, static_cast<int>(std::lround(2 * M_PI * std::sin(th) / rho)));
        for (int i = 0; i < n; ++i) {
          const double a = 2 * M_PI * (i + 0.5 * (k % 2)) / n;
          m.points.push_back({std::sin(th) * std::cos(a), std::sin(th) * std::sin(a), std::cos(th)});
          m.owner.push_back(0);
        }
      }
      m.points.push_back({0, 0, 1});
      m.owner.push_back(0);
      m.curves.push_back(rim);
      Patch p;
      p.tag = 1;
      p.loops.push_back(Loop{{CurveRef{0, false}}});
      m.patches.push_back(p);
      const MeshResult r = mesh(m);
      require_surface_ok(m, r, 1);
    }
  }
}

namespace {

struct Shape {
  const char* name;
  Model (*make)(double);
  long euler;
  std::vector<double> rhos;
};

const std::vector<Shape>& shapes() {
  static const std::vector<Shape> s = {
      {"torus", generate_torus, 0, {0.6, 0.35, 0.1}},
      {"cylinder-sphere", generate_cylinder_sphere, 1, {0.2, 0.09, 0.04}},
      {"cylinder-cuboid", generate_cylinder_cuboid, 2, {0.25, 0.15, 0.06}},
      {"sphere-cap", generate_sphere_cap, 1, {0.1, 0.04, 0.015}},
  };
  return s;
}

}  // namespace

TEST_CASE("the paper's surfaces at several sizes: closed, oriented, nothing lost, Definition 4 d)",
          "[surface]") {
  for (const Shape& shape : shapes()) {
    for (double rho : shape.rhos) {
      CAPTURE(shape.name, rho);
      const Model m = shape.make(rho);
      const MeshResult r = mesh(m);
      require_surface_ok(m, r, shape.euler);
      // Each triangle is oriented by its patch's normal: the stitched surface is
      // consistently oriented, which require_surface_ok checks edge by edge.
      REQUIRE(r.triangle_patch.size() == r.triangles.size());
    }
  }
}

TEST_CASE("perturbed clouds: every point moved off the surface by up to half the spacing",
          "[surface]") {
  // Valid clouds, however rough: each must mesh (no MeshError) and validate, on
  // every seed. A failure names the shape, jitter and seed to reproduce it.
  for (const Shape& shape : shapes()) {
    const double rho = shape.rhos[1];  // the paper's size
    for (double jitter : {0.1, 0.3, 0.5}) {
      // 30 seeds at the full jitter, 10 at the milder ones (the test stays near 2 s).
      const std::uint64_t n_seeds = jitter == 0.5 ? 30 : 10;
      for (std::uint64_t seed = 1; seed <= n_seeds; ++seed) {
        const std::uint64_t rng_seed = seed * 1000 + static_cast<std::uint64_t>(jitter * 10);
        CAPTURE(shape.name, rho, jitter, seed, rng_seed);
        Model m = shape.make(rho);
        test::Rng rng(rng_seed);
        // Seam points move too, keeping their one index: the patches still share them.
        for (auto& p : m.points) {
          p.x += jitter * rho * rng.uniform(-0.5, 0.5);
          p.y += jitter * rho * rng.uniform(-0.5, 0.5);
          p.z += jitter * rho * rng.uniform(-0.5, 0.5);
        }
        MeshResult r;
        REQUIRE_NOTHROW(r = mesh(m));
        require_surface_ok(m, r, shape.euler);
      }
    }
  }
}

TEST_CASE("a cloud far from any surface ends with a MeshError, not a hang", "[surface][bad]") {
  // Points scattered through a ball with a loop around its equator: no surface.
  Model m;
  test::Rng rng(7);
  Curve loop;
  for (int i = 0; i < 40; ++i) {
    m.points.push_back({std::cos(2 * M_PI * i / 40), std::sin(2 * M_PI * i / 40), 0});
    m.owner.push_back(-1);
    loop.points.push_back(static_cast<std::uint32_t>(i));
  }
  loop.points.push_back(0);
  while (m.points.size() < 3000) {
    const Point3 p{rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)};
    if (p.x * p.x + p.y * p.y + p.z * p.z < 0.8) {
      m.points.push_back(p);
      m.owner.push_back(0);
    }
  }
  m.curves.push_back(loop);
  Patch patch;
  patch.loops.push_back(Loop{{CurveRef{0, false}}});
  m.patches.push_back(patch);
  try {
    const MeshResult r = mesh(m);
    // If it does close, the result must still pass every check of validate().
    const ValidationReport v = validate(m, r);
    CAPTURE(v.messages.empty() ? std::string() : v.messages.front());
    CHECK(v.ok());
  } catch (const MeshError& e) {
    CHECK(e.patch() == 0);
    CHECK(!e.front().empty());
  }
}

TEST_CASE("mesh_surface counts the points its front places, and the count changes nothing", "[surface][progress]") {
  const Model m = generate_sphere_cap(0.05);
  const detail::PreparedModel prepared = detail::prepare_model(m);
  for (std::size_t p = 0; p < m.patches.size(); ++p) {
    CAPTURE(p);
    const detail::SurfaceProblem problem = detail::make_surface_patch(prepared, p).problem;
    std::atomic<std::size_t> placed{0};
    const auto counted = detail::mesh_surface(problem, nullptr, nullptr, &placed);
    // A clean cloud: one front, which meets every point once.
    CHECK(placed.load() == problem.points.size());
    CHECK(counted == detail::mesh_surface(problem));
  }
}
