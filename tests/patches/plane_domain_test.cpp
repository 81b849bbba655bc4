// Geometric preconditions of Theorem 4, checked before meshing: each bad domain
// is an InputError naming the line of the offending record.
#include <catch2/catch.hpp>

#include <sdmesh/error.h>
#include <sdmesh/io.h>
#include <sdmesh/mesh.h>
#include <sdmesh/validate.h>

#include "test_models.h"

using namespace sdmesh;

namespace {

// Meshes MPC text and returns the InputError's message (fails if none is thrown).
std::string input_error(const std::string& text, long expected_line) {
  const Model m = read_mpc_string(text, "bad.mpc");
  try {
    mesh(m);
  } catch (const InputError& e) {
    CHECK(e.file() == "bad.mpc");
    CHECK(e.line() == expected_line);
    return e.what();
  }
  FAIL("no InputError");
  return {};
}

const char* kSquareHead =
    "mpc 1\n"
    "points 9\n"
    "0 0 0 -1\n"      // line 3: point 0
    "4 0 0 -1\n"
    "4 4 0 -1\n"
    "0 4 0 -1\n";

}  // namespace

TEST_CASE("self-intersecting loop", "[plane][bad]") {
  const std::string text =
      "mpc 1\npoints 4\n0 0 0 -1\n4 4 0 -1\n4 0 0 -1\n0 4 0 -1\n"
      "curves 1\n5 0 1 2 3 0\npatches 1\n1 1 1 1\n";
  const std::string what = input_error(text, 10);
  CHECK(what.find("intersect") != std::string::npos);
}

TEST_CASE("hole outside its outer loop", "[plane][bad]") {
  const std::string text = std::string(kSquareHead) +
                           "10 1 0 -1\n10 2 0 -1\n11 2 0 -1\n11 1 0 -1\n2 2 0 0\n"
                           "curves 2\n5 0 1 2 3 0\n5 4 5 6 7 4\npatches 1\n1 2 1 1 1 2\n";
  const std::string what = input_error(text, 16);
  CHECK(what.find("outside its outer loop") != std::string::npos);
}

TEST_CASE("hole running counter-clockwise", "[plane][bad]") {
  const std::string text = std::string(kSquareHead) +
                           "1 1 0 -1\n2 1 0 -1\n2 2 0 -1\n1 2 0 -1\n3 3 0 0\n"
                           "curves 2\n5 0 1 2 3 0\n5 4 5 6 7 4\npatches 1\n1 2 1 1 1 2\n";
  const std::string what = input_error(text, 16);
  CHECK(what.find("inside another loop") != std::string::npos);
}

TEST_CASE("duplicate points", "[plane][bad]") {
  const std::string text = std::string(kSquareHead) +
                           "1 1 0 -1\n1 2 0 -1\n2 2 0 -1\n2 1 0 -1\n1 2 0 0\n"
                           "curves 2\n5 0 1 2 3 0\n5 4 5 6 7 4\npatches 1\n1 2 1 1 1 2\n";
  const std::string what = input_error(text, 11);  // point 8 duplicates point 5
  CHECK(what.find("same coordinates") != std::string::npos);
}

TEST_CASE("interior point outside the domain or in a hole or on the boundary", "[plane][bad]") {
  const std::string loops = "curves 2\n5 0 1 2 3 0\n5 4 5 6 7 4\npatches 1\n1 2 1 1 1 2\n";
  const std::string hole = "1 1 0 -1\n1 2 0 -1\n2 2 0 -1\n2 1 0 -1\n";
  CHECK(input_error(std::string(kSquareHead) + hole + "5 5 0 0\n" + loops, 11)
            .find("outside the domain") != std::string::npos);
  CHECK(input_error(std::string(kSquareHead) + hole + "1.5 1.5 0 0\n" + loops, 11)
            .find("outside the domain") != std::string::npos);
  CHECK(input_error(std::string(kSquareHead) + hole + "4 3 0 0\n" + loops, 11)
            .find("on a boundary segment") != std::string::npos);
}

TEST_CASE("outer loop running clockwise: the patch normal is -z", "[plane]") {
  // Every loop of the patch runs clockwise: valid, the patch faces -z, and its
  // triangles run clockwise seen from +z (counter-clockwise from its normal).
  const std::string text =
      "mpc 1\npoints 5\n0 0 0 -1\n0 1 0 -1\n1 1 0 -1\n1 0 0 -1\n0.4 0.45 0 0\n"
      "curves 1\n5 0 1 2 3 0\npatches 1\n1 1 1 1\n";
  const Model m = read_mpc_string(text, "cw.mpc");
  const MeshResult r = mesh(m);
  REQUIRE(r.triangles.size() == 4);
  for (const auto& t : r.triangles) {
    const Point3 &a = m.points[t[0]], &b = m.points[t[1]], &c = m.points[t[2]];
    CHECK((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x) < 0);
  }
  CHECK(r.flipped_patches.empty());
  CHECK(validate(m, r).ok());
  // A clockwise "hole" inside a clockwise outer loop is still an error.
  const std::string nested =
      "mpc 1\npoints 8\n0 0 0 -1\n0 4 0 -1\n4 4 0 -1\n4 0 0 -1\n"
      "1 1 0 -1\n1 2 0 -1\n2 2 0 -1\n2 1 0 -1\n"
      "curves 2\n5 0 1 2 3 0\n5 4 5 6 7 4\npatches 1\n1 2 1 1 1 2\n";
  CHECK(input_error(nested, 15).find("lies inside another loop") != std::string::npos);
}

TEST_CASE("among thousands of interior points the first one outside the domain or on its boundary is named",
          "[plane][bad]") {
  // The check answers most points by cells that no loop segment's box meets (one
  // winding number per cell); a bad point must be found wherever it falls: deep in
  // a hole, just inside or outside a loop, on a loop, beyond the loops' box, in a
  // cell whose other points are inside, and the first of several is named.
  using test::XY;
  const std::vector<std::vector<XY>> loops = {{{0, 0}, {4, 0}, {4, 4}, {0, 4}},
                                              {{1, 1}, {1, 2}, {2, 2}, {2, 1}},  // a square hole
                                              {{3, 2.5}, {2.6, 3.4}, {3.3, 3.1}}};  // a slanted one
  test::Rng rng(7);
  std::vector<XY> good;
  for (int i = 0; i < 70; ++i)
    for (int j = 0; j < 70; ++j) {
      const XY q{(i + rng.uniform(0.2, 0.8)) * 4 / 70, (j + rng.uniform(0.2, 0.8)) * 4 / 70};
      if (test::boundary_distance(loops, q) < 0.02 || (q.x > 1 && q.x < 2 && q.y > 1 && q.y < 2) ||
          test::inside(loops[2], q))
        continue;
      good.push_back(q);
    }
  REQUIRE(good.size() > 4000);
  const std::uint32_t n_loop = 11;
  {  // all good: meshes
    const Model m = test::plane_model(loops, good);
    CHECK(validate(m, mesh(m)).ok());
  }
  struct Bad {
    XY q;
    const char* what;
  };
  const Bad bad[] = {{{1.5, 1.5}, "outside the domain"},        {{1.0 + 1e-12, 1.5}, "outside the domain"},
                     {{1.0 - 1e-12, 1.5}, nullptr},              {{1.0, 1.25}, "on a boundary segment"},
                     {{4.0, 3.1}, "on a boundary segment"},      {{4.0 + 1e-9, 3.1}, "outside the domain"},
                     {{-3, 9}, "outside the domain"},            {{3.0, 2.9}, "outside the domain"},
                     {{1.5, 2.0}, "on a boundary segment"}};
  for (const Bad& b : bad) {
    for (std::size_t at : {std::size_t{0}, good.size() / 2, good.size()}) {
      std::vector<XY> pts = good;
      pts.insert(pts.begin() + static_cast<std::ptrdiff_t>(at), b.q);
      // A second bad point later on: the first one is named.
      pts.push_back({1.75, 1.25});
      const Model m = test::plane_model(loops, pts);
      const std::uint32_t first = n_loop + static_cast<std::uint32_t>(b.what ? at : pts.size() - 1);
      INFO("bad point (" << b.q.x << ", " << b.q.y << ") at " << at);
      try {
        mesh(m);
        FAIL("no InputError");
      } catch (const InputError& e) {
        const std::string what = e.what();
        CHECK(what.find("point " + std::to_string(first) + " ") != std::string::npos);
        CHECK(what.find(b.what ? b.what : "outside the domain") != std::string::npos);
      }
    }
  }
}
