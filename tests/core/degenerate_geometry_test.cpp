// Degenerate but valid geometry (issue 6, item 2) beyond the plane mesher's own
// degenerate tests: strongly graded spacing (1:1000), a very thin patch, patches a
// hair's width apart, and the surface generators' co-spherical clouds scaled by
// 1e-6 and 1e6 and translated by 1e6. Each must give a mesh that passes every
// check of validate() (nothing lost, orientation, manifold, Delaunay / Definition
// 4 d), no folds or degenerate triangles), with the input's Euler characteristic.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <vector>

#include <sdmesh/generate.h>
#include <sdmesh/mesh.h>
#include <sdmesh/model.h>
#include <sdmesh/validate.h>

#include "test_models.h"

using namespace sdmesh;
using sdmesh::test::XY;

namespace {

void require_valid(const Model& m, long chi) {
  Options o;
  o.threads = 2;
  const MeshResult r = mesh(m, o);
  const ValidationReport v = validate(m, r);
  INFO((v.messages.empty() ? std::string() : v.messages.front()));
  CHECK(v.ok());
  CHECK(v.n_lost_points == 0);
  CHECK(v.n_delaunay_violations == 0);
  CHECK(v.euler_characteristic == chi);
}

std::vector<XY> rectangle(double w, double h, int nx, int ny) {
  std::vector<XY> p;
  for (int i = 0; i < nx; ++i) p.push_back({w * i / nx, 0});
  for (int j = 0; j < ny; ++j) p.push_back({w, h * j / ny});
  for (int i = nx; i > 0; --i) p.push_back({w * i / nx, h});
  for (int j = ny; j > 0; --j) p.push_back({0, h * j / ny});
  return p;
}

}  // namespace

TEST_CASE("graded spacing 1:1000 in the plane", "[plane][degenerate]") {
  // A unit square with spacing 0.05 far away and 5e-5 in a corner cluster.
  test::Rng rng(5);
  std::vector<XY> interior;
  for (int i = 1; i < 20; ++i)
    for (int j = 1; j < 20; ++j)
      if (i > 2 || j > 2) interior.push_back({0.05 * i + rng.uniform(-0.01, 0.01), 0.05 * j + rng.uniform(-0.01, 0.01)});
  for (int i = 1; i < 40; ++i)
    for (int j = 1; j < 40; ++j) interior.push_back({0.02 + 5e-5 * i, 0.02 + 5e-5 * j});
  require_valid(test::plane_model({rectangle(1, 1, 20, 20)}, interior), 1);
}

TEST_CASE("a very thin patch: 1 x 1e-6 with a row of interior points", "[plane][degenerate]") {
  std::vector<XY> interior;
  for (int i = 1; i < 100; ++i) interior.push_back({0.01 * i + 0.003, 0.5e-6});
  require_valid(test::plane_model({rectangle(1, 1e-6, 100, 1)}, interior), 1);
}

TEST_CASE("two patches a hair's width apart", "[plane][degenerate]") {
  // Two unit squares, separate bodies, 1e-12 apart along x = 1.
  const Model a = test::plane_model({rectangle(1, 1, 10, 10)}, {{0.5, 0.5}, {0.25, 0.75}}, 1);
  const Model b = test::plane_model({rectangle(1, 1, 10, 10)}, {{0.5, 0.5}, {0.75, 0.25}}, 2);
  require_valid(test::concatenate(a, test::shifted(b, 1 + 1e-12)), 2);
}

TEST_CASE("co-spherical clouds scaled by 1e-6 and 1e6 and translated by 1e6", "[surface][degenerate]") {
  struct Shape {
    const char* name;
    Model model;
    long chi;
  };
  for (Shape s : {Shape{"sphere-cap", generate_sphere_cap(0.1), 1}, Shape{"torus", generate_torus(0.3), 0},
                  Shape{"cylinder-cuboid", generate_cylinder_cuboid(0.2), 2}}) {
    for (const auto& [scale, shift] : {std::pair{1e-6, 0.0}, std::pair{1e6, 0.0}, std::pair{1.0, 1e6},
                                       std::pair{1e-6, 1.0}}) {
      INFO(s.name << " scaled by " << scale << ", moved by " << shift);
      Model m = s.model;
      for (auto& q : m.points) q = {q.x * scale + shift, q.y * scale + shift, q.z * scale - shift};
      require_valid(m, s.chi);
    }
  }
}
