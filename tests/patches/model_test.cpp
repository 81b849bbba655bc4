#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <sdmesh/error.h>
#include <sdmesh/model.h>

using namespace sdmesh;

namespace {

// The unit square as two curves (0 1 2 and 2 3 0) plus interior point 4.
Model two_curve_square() {
  Model m;
  m.points = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0.5, 0.5, 0}};
  m.owner = {-1, -1, -1, -1, 0};
  m.curves = {Curve{{0, 1, 2}}, Curve{{2, 3, 0}}};
  m.patches = {Patch{1, {Loop{{CurveRef{0, false}, CurveRef{1, false}}}}, {}}};
  return m;
}

// A cylinder as one patch: bottom circle, seam, top circle; the seam is used both ways.
Model cylinder() {
  Model m;
  for (int z = 0; z < 2; ++z) {
    for (int i = 0; i < 4; ++i) {
      const double a = i * std::acos(-1.0) / 2;
      m.points.push_back({std::cos(a), std::sin(a), double(z)});
      m.owner.push_back(-1);
    }
  }
  m.curves = {Curve{{0, 1, 2, 3, 0}}, Curve{{0, 4}}, Curve{{4, 5, 6, 7, 4}}};
  m.patches = {Patch{0, {Loop{{CurveRef{0, false}, CurveRef{1, false}, CurveRef{2, true},
                                CurveRef{1, true}}}}, {}}};
  return m;
}

void require_error(const Model& m, long line, const std::string& fragment) {
  try {
    check_model(m);
    FAIL("no InputError");
  } catch (const InputError& e) {
    CAPTURE(e.what());
    CHECK(e.line() == line);
    CHECK(std::string(e.what()).find(fragment) != std::string::npos);
  }
}

}  // namespace

TEST_CASE("patch_loops concatenates curves as the loop uses them", "[patches][model]") {
  Model m = two_curve_square();
  REQUIRE_NOTHROW(check_model(m));
  CHECK(patch_loops(m, 0) == std::vector<std::vector<std::uint32_t>>{{0, 1, 2, 3}});
  // The same loop run backwards: -2 -1.
  m.patches[0].loops[0].curves = {CurveRef{1, true}, CurveRef{0, true}};
  m.owner[4] = 0;
  REQUIRE_NOTHROW(check_model(m));
  CHECK(patch_loops(m, 0) == std::vector<std::vector<std::uint32_t>>{{0, 3, 2, 1}});
  CHECK_THROWS_AS(patch_loops(m, 1), std::out_of_range);
}

TEST_CASE("a seam used twice by one patch, once each way, is valid", "[patches][model]") {
  const Model m = cylinder();
  REQUIRE_NOTHROW(check_model(m));
  CHECK(patch_loops(m, 0) ==
        std::vector<std::vector<std::uint32_t>>{{0, 1, 2, 3, 0, 4, 7, 6, 5, 4}});
  CHECK_FALSE(is_plane(m));
  CHECK(interior_points(m) == std::vector<std::vector<std::uint32_t>>{{}});
}

TEST_CASE("interior_points groups points by owner in input order", "[patches][model]") {
  Model m = two_curve_square();
  m.patches.push_back(m.patches[0]);
  m.patches[1].loops[0].curves = {CurveRef{1, true}, CurveRef{0, true}};
  m.points.push_back({0.2, 0.2, 0});
  m.points.push_back({0.7, 0.2, 0});
  m.owner = {-1, -1, -1, -1, 1, 0, 1};
  REQUIRE_NOTHROW(check_model(m));
  CHECK(interior_points(m) == std::vector<std::vector<std::uint32_t>>{{5}, {4, 6}});
  CHECK(is_plane(m));
  m.points[6].z = -0.0;  // -0 == 0: still a plane
  CHECK(is_plane(m));
  m.points[6].z = 1e-300;
  CHECK_FALSE(is_plane(m));
}

TEST_CASE("check_model names the in-memory model when there is no file", "[patches][model]") {
  Model m = two_curve_square();
  m.owner.pop_back();
  CHECK_THROWS_WITH(check_model(m), "<model>: the model has 5 points but 4 owners");
  m = two_curve_square();
  m.points[4].y = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_WITH(check_model(m), "<model>: point 4 has a coordinate that is not finite");
}

TEST_CASE("check_model reports each rule at the record's line", "[patches][model]") {
  Model base = two_curve_square();
  base.source.file = "m.mpc";
  base.source.point_line = {3, 4, 5, 6, 7};
  base.source.curve_line = {9, 10};
  base.source.patch_line = {12};
  REQUIRE_NOTHROW(check_model(base));

  Model m = base;
  m.owner[4] = 1;
  require_error(m, 7, "point 4 has owner 1, not in [-1, 1)");
  m = base;
  m.owner[4] = -2;
  require_error(m, 7, "point 4 has owner -2");
  m = base;
  m.curves[1].points = {2};
  require_error(m, 10, "curve 2 has 1 point(s); a curve needs at least 2");
  m = base;
  m.curves[1].points = {2, 3, 9};
  require_error(m, 10, "curve 2 refers to point 9, out of range (5 points)");
  m = base;
  m.curves[1].points = {2, 3, 3, 0};
  require_error(m, 10, "curve 2 repeats point 3");
  m = base;
  m.patches[0].loops.clear();
  require_error(m, 12, "patch 0 has no loops");
  m = base;
  m.patches[0].loops.push_back(Loop{});
  require_error(m, 12, "patch 0, loop 2 has no curves");
  m = base;
  m.patches[0].loops[0].curves[1].curve = 2;
  require_error(m, 12, "patch 0, loop 1 refers to curve 3, out of range (2 curves)");
  m = base;
  m.curves[0].points = {0, 1};
  m.patches[0].loops[0].curves = {CurveRef{0, false}, CurveRef{0, true}};
  require_error(m, 12, "patch 0, loop 1 has only 2 point(s); a loop needs at least 3");
  m = base;
  m.patches[0].loops[0].curves[1].reversed = true;
  require_error(m, 12, "curve -2 starts at point 0 but curve +1 ends at point 2");
  m = base;
  m.patches[0].loops[0].curves.pop_back();
  require_error(m, 12, "patch 0, loop 1 does not close: it starts at point 0 but ends at point 2");
  m = base;
  m.patches.push_back(m.patches[0]);
  m.source.patch_line.push_back(13);
  CHECK_NOTHROW(sdmesh::check_model(m));  // two patches, one seam run the same way: valid
  m = base;
  m.patches[0].loops.push_back(m.patches[0].loops[0]);
  require_error(m, 12, "curve 1 is used twice in the same direction by patch 0");
  m = base;
  m.owner[1] = 0;
  require_error(m, 4, "point 1 lies on curve 1 but has owner 0; curve points must have owner -1");
  m = base;
  m.owner[4] = -1;
  require_error(m, 7, "point 4 has owner -1 but lies on no curve");
}

TEST_CASE("check_model rejects a third use of a curve", "[patches][model]") {
  Model m = two_curve_square();
  Patch reversed = m.patches[0];
  reversed.loops[0].curves = {CurveRef{1, true}, CurveRef{0, true}};
  m.patches = {m.patches[0], reversed, m.patches[0]};
  m.source.patch_line = {20, 21, 22};
  require_error(m, 22, "curve 1 is used a third time (by patch 2)");
}
