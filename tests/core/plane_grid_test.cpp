// The plane mesher's point grid (core/plane_grid.h): its disk query must return
// exactly the points the k-d tree's test accepts, whatever the spread, scale or
// offset of the points, and it must hand clumped points back to the tree.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <sdmesh/error.h>
#include <sdmesh/generate.h>

#include "core/plane_grid.h"
#include "core/spatial_index.h"
#include "patches/plane_domain.h"
#include "brute_force.h"
#include "test_models.h"

using namespace sdmesh;
using namespace sdmesh::detail;
using namespace sdmesh::test;

namespace {

// Queries around the points at radii from far below to far above the spacing,
// each compared with the brute-force set and the k-d tree's set.
void check_queries(const std::string& name, std::vector<Vec2> given, std::uint64_t seed) {
  CAPTURE(name);
  PlaneGrid grid;
  const std::vector<std::uint32_t> order = grid.build(given);
  REQUIRE(order.size() == given.size());
  std::vector<Vec2> pts(given.size());
  for (std::size_t i = 0; i < pts.size(); ++i) pts[i] = given[order[i]];
  grid.attach(pts);
  PointIndex2 tree(pts);
  double x0 = pts[0].x, x1 = x0, y0 = pts[0].y, y1 = y0;
  for (const Vec2& p : pts) x0 = std::min(x0, p.x), x1 = std::max(x1, p.x), y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
  const double size = std::max(x1 - x0, y1 - y0);
  test::Rng rng(seed);
  for (int q = 0; q < 400; ++q) {
    // Centres on points, between points and outside the box; radii 1e-6 .. 3 x size.
    const Vec2& p = pts[rng.next() % pts.size()];
    Vec2 c = p;
    if (q % 3 == 1) c = {p.x + size * rng.uniform(-0.01, 0.01), p.y + size * rng.uniform(-0.01, 0.01)};
    if (q % 3 == 2) c = {x0 + size * rng.uniform(-0.5, 1.5), y0 + size * rng.uniform(-0.5, 1.5)};
    const double r = size * std::pow(10.0, rng.uniform(-6, 0.5));
    // A radius through a point exactly: the strict test must agree there too.
    const double r_exact = q % 5 == 0 ? std::sqrt((c.x - p.x) * (c.x - p.x) + (c.y - p.y) * (c.y - p.y)) : r;
    CAPTURE(q, c.x, c.y, r_exact);
    std::vector<std::uint32_t> got, from_tree;
    grid.radius_query(c, r_exact, got);
    tree.radius_query(c, r_exact, from_tree);
    std::sort(got.begin(), got.end());
    std::sort(from_tree.begin(), from_tree.end());
    REQUIRE(got == brute_ball(pts, c, r_exact));
    // The tree prunes by its boxes in floating point: never more than the test.
    REQUIRE(std::includes(got.begin(), got.end(), from_tree.begin(), from_tree.end()));
  }
}

}  // namespace

TEST_CASE("plane grid: disk queries return exactly the points within the radius", "[plane][grid]") {
  test::Rng rng(7);
  std::vector<Vec2> uniform, lattice, line, far, tiny, wide;
  for (int i = 0; i < 3000; ++i) uniform.push_back({rng.uniform(), rng.uniform()});
  for (int i = 0; i < 40; ++i)
    for (int j = 0; j < 40; ++j) lattice.push_back({0.1 * i, 0.1 * j});
  for (int i = 0; i < 2000; ++i) line.push_back({rng.uniform(-1, 1), 1e-9 * rng.uniform()});
  for (int i = 0; i < 2000; ++i) far.push_back({1e6 + rng.uniform(), -3e7 + rng.uniform()});
  for (int i = 0; i < 2000; ++i) tiny.push_back({1e-200 * rng.uniform(), 1e-200 * rng.uniform()});
  for (int i = 0; i < 2000; ++i) wide.push_back({1e70 * rng.uniform(-1, 1), 1e70 * rng.uniform(-1, 1)});
  check_queries("uniform", uniform, 1);
  check_queries("lattice", lattice, 2);
  check_queries("nearly collinear", line, 3);
  check_queries("translated far", far, 4);
  check_queries("tiny coordinates", tiny, 5);
  check_queries("huge coordinates", wide, 6);
  check_queries("one point", {{0.5, 0.5}}, 7);
  check_queries("two points", {{0, 0}, {1, 1}}, 8);
}

TEST_CASE("plane grid: clumped points are left to the k-d tree", "[plane][grid]") {
  test::Rng rng(9);
  std::vector<Vec2> spread, clumped;
  for (int i = 0; i < 5000; ++i) spread.push_back({rng.uniform(), rng.uniform()});
  for (int i = 0; i < 16; ++i) clumped.push_back({rng.uniform(), rng.uniform()});
  for (int i = 0; i < 5000; ++i) clumped.push_back({0.5 + 1e-9 * rng.uniform(), 0.5 + 1e-9 * rng.uniform()});
  PlaneGrid a, b;
  a.build(spread);
  b.build(clumped);
  CHECK(a.usable());
  CHECK_FALSE(b.usable());
  // Clumped or not, the queries stay exact.
  check_queries("clumped", clumped, 10);
}

TEST_CASE("plane domain: a repeated point is named whether the grid or the sort finds it", "[plane][grid]") {
  for (const bool clumped : {false, true}) {
    CAPTURE(clumped);
    test::Rng rng(11);
    std::vector<test::XY> interior;
    for (int i = 0; i < 2000; ++i) {
      const double s = clumped ? 1e-9 : 1.0;
      interior.push_back({0.5 + s * rng.uniform(-0.4, 0.4), 0.5 + s * rng.uniform(-0.4, 0.4)});
    }
    interior.push_back(interior[700]);  // point 4 + 2000 repeats point 4 + 700
    const Model m = test::plane_model({{{0, 0}, {1, 0}, {1, 1}, {0, 1}}}, interior);
    try {
      make_plane_patch(prepare_model(m), 0);
      FAIL("no InputError");
    } catch (const InputError& e) {
      CHECK(std::string(e.what()).find("point 2004 has the same coordinates as point 704") != std::string::npos);
    }
  }
}
