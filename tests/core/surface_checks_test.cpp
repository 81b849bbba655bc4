// core/surface_checks.h: what the surface mesher checks before a patch's
// triangles leave it, on hand-made triangles that break one property each.
#include <catch2/catch.hpp>

#include "core/surface_checks.h"

using namespace sdmesh::detail;

namespace {

// A unit square (loop 0 1 2 3, counter-clockwise seen from +z) with its centre 4,
// lifted a little so that the patch is not flat.
SurfaceProblem square() {
  SurfaceProblem p;
  p.points = {{0, 0, 0}, {1, 0, 0.1}, {1, 1, 0}, {0, 1, 0.1}, {0.5, 0.5, 0.05}};
  p.loops = {{0, 1, 2, 3}};
  return p;
}

const std::vector<std::array<std::uint32_t, 3>> kFan = {{0, 1, 4}, {1, 2, 4}, {2, 3, 4}, {3, 0, 4}};

}  // namespace

TEST_CASE("surface checks: a closed fan is sound and Delaunay", "[core][surface]") {
  REQUIRE(unsound(square(), kFan).empty());
  REQUIRE(count_d_violations(square(), kFan) == 0);
}

TEST_CASE("surface checks: each broken property is named", "[core][surface]") {
  const SurfaceProblem p = square();
  // A lost point: the square as two triangles, its centre in neither.
  REQUIRE(unsound(p, {{0, 1, 2}, {0, 2, 3}}).find("point 4 was not reached") != std::string::npos);
  // An edge twice the same way.
  auto twice = kFan;
  twice.push_back({0, 1, 4});
  REQUIRE(unsound(p, twice) == "an edge used twice the same way");
  // A loop segment left open.
  REQUIRE(unsound(p, {{0, 1, 4}, {1, 2, 4}, {2, 3, 4}}) == "a loop segment left open");
  // An edge inside the patch with one triangle: the centre joined by a cap the
  // other way round leaves 4 -> 0 open.
  REQUIRE(unsound(p, {{0, 1, 4}, {1, 2, 4}, {2, 3, 4}, {3, 0, 2}, {0, 4, 2}}).size() > 0);
}

TEST_CASE("surface checks: two fans at one point", "[core][surface]") {
  // Two squares touching at their corner 6, each a fan around its own centre (7,
  // 8): one patch whose two loops meet at 6, so 6 carries two fans.
  SurfaceProblem p;
  p.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {2, 1, 0}, {2, 2, 0},
              {1, 2, 0}, {1, 1, 0}, {0.5, 0.5, 0.01}, {1.5, 1.5, 0.01}};
  p.loops = {{0, 1, 6, 2}, {6, 3, 4, 5}};
  const std::vector<std::array<std::uint32_t, 3>> t = {{0, 1, 7}, {1, 6, 7}, {6, 2, 7}, {2, 0, 7},
                                                       {6, 3, 8}, {3, 4, 8}, {4, 5, 8}, {5, 6, 8}};
  REQUIRE(unsound(p, t) == "point 6 has more than one fan of triangles");
}

TEST_CASE("surface checks: an edge breaking Definition 4 d) is counted", "[core][surface]") {
  // A thin rhombus split along its long diagonal: each triangle's sphere holds the
  // other's far corner.
  SurfaceProblem p;
  p.points = {{0, 0, 0}, {2, 0, 0}, {1, 0.2, 0}, {1, -0.2, 0}};
  p.loops = {{0, 3, 1, 2}};
  REQUIRE(count_d_violations(p, {{0, 1, 2}, {1, 0, 3}}) == 1);
  REQUIRE(count_d_violations(p, {{2, 0, 3}, {3, 1, 2}}) == 0);  // the short diagonal
}
