// Constraints inside a plane domain (issue 15, item 1): curves embedded in a patch
// (open chains ending inside, chains meeting at points of any degree, closed chains
// that are not holes) come out as edges with a triangle on each side, every other
// interior edge is locally Delaunay (the constrained Delaunay triangulation, by the
// Lee-Lin lemma), the triangle count is the Euler count of the domain, nothing is
// lost; the certificate misses no constraint; bad constraints are InputErrors.
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <sdmesh/error.h>
#include <sdmesh/io.h>
#include <sdmesh/mesh.h>
#include <sdmesh/validate.h>

#include "core/predicates.h"
#include "generate/splitmix.h"
#include "temp_dir.h"
#include "test_models.h"

using namespace sdmesh;

namespace {

// A w x w square (4 corners, 2 points a side between them), the given constraint
// chains (each a list of points, closed when its ends coincide), and interior
// points on a jittered grid kept at least `gap` from every chain.
Model square_with_chains(double w, const std::vector<std::vector<Point3>>& chains, int grid, double gap,
                         std::uint64_t seed) {
  Model m;
  m.source.file = "chains";
  const std::vector<Point3> boundary = {{0, 0, 0}, {w / 3, 0, 0}, {2 * w / 3, 0, 0}, {w, 0, 0},
                                        {w, w / 3, 0}, {w, 2 * w / 3, 0}, {w, w, 0}, {2 * w / 3, w, 0},
                                        {w / 3, w, 0}, {0, w, 0}, {0, 2 * w / 3, 0}, {0, w / 3, 0}};
  test::add_curve(m, boundary, /*closed=*/true);
  Patch patch;
  patch.loops.push_back(Loop{{CurveRef{0, false}}});
  // Chain points, shared where chains meet (same coordinates, one point).
  auto index_of = [&](const Point3& q) {
    for (std::uint32_t i = 0; i < m.points.size(); ++i)
      if (m.points[i].x == q.x && m.points[i].y == q.y) return i;
    m.points.push_back(q);
    m.owner.push_back(-1);
    return static_cast<std::uint32_t>(m.points.size() - 1);
  };
  for (const auto& chain : chains) {
    Curve c;
    for (const Point3& q : chain) c.points.push_back(index_of(q));
    patch.embedded.push_back(static_cast<std::uint32_t>(m.curves.size()));
    m.curves.push_back(c);
  }
  m.patches.push_back(patch);
  test::add_jittered_grid(m, w, grid, seed, chains, gap);
  return m;
}

// Edges with a triangle each way.
std::set<std::pair<std::uint32_t, std::uint32_t>> inner_edges(const MeshResult& r) {
  std::set<std::pair<std::uint32_t, std::uint32_t>> directed, both;
  for (const auto& t : r.triangles)
    for (int k = 0; k < 3; ++k) directed.insert({t[k], t[(k + 1) % 3]});
  for (const auto& [a, b] : directed)
    if (directed.count({b, a})) both.insert({std::min(a, b), std::max(a, b)});
  return both;
}

const std::vector<std::vector<Point3>> kChains = {
    {{1, 1, 0}, {2, 1.3, 0}, {3, 1, 0}},                       // a crack, both ends inside
    {{2, 3.2, 0}, {2, 2.4, 0}},                                // a Y: three chains at (2, 2.4)
    {{2, 2.4, 0}, {1.3, 2, 0}},
    {{2, 2.4, 0}, {2.9, 2.1, 0}},
    {{0.5, 3.1, 0}, {1.1, 3.6, 0}, {0.4, 3.7, 0}, {0.5, 3.1, 0}},  // closed, not a hole
    {{3.3, 3.3, 0}, {4, 4, 0}},                                // from a boundary corner inward
};

// The constrained Delaunay property by brute force, independent of validate(): no
// point strictly inside a triangle's circumcircle is visible from the triangle (the
// segment from its centroid to the point crosses no loop or embedded segment).
// Exact incircle and orientation signs; O(T n S), for small domains.
std::size_t brute_force_cdt_violations(const Model& m, const MeshResult& r) {
  using detail::Vec2;
  std::vector<Vec2> P;
  for (const auto& q : m.points) P.push_back({q.x, q.y});
  // Walls: the curves the patches' loops run and those embedded in them.
  std::vector<std::pair<std::uint32_t, std::uint32_t>> walls;
  auto add = [&](std::uint32_t curve) {
    const auto& c = m.curves[curve].points;
    for (std::size_t k = 0; k + 1 < c.size(); ++k) walls.push_back({c[k], c[k + 1]});
  };
  for (const Patch& p : m.patches) {
    for (const Loop& l : p.loops)
      for (const CurveRef& ref : l.curves) add(ref.curve);
    for (std::uint32_t c : p.embedded) add(c);
  }
  auto blocked = [&](const Vec2& from, std::uint32_t q) {
    for (const auto& [a, b] : walls) {
      if (a == q || b == q) continue;
      const int s1 = detail::orient2d(P[a], P[b], from), s2 = detail::orient2d(P[a], P[b], P[q]);
      const int s3 = detail::orient2d(from, P[q], P[a]), s4 = detail::orient2d(from, P[q], P[b]);
      if (s1 * s2 < 0 && s3 * s4 <= 0) return true;
    }
    return false;
  };
  std::size_t bad = 0;
  for (const auto& t : r.triangles) {
    const Vec2 &A = P[t[0]], &B = P[t[1]], &C = P[t[2]];
    const Vec2 centroid{(A.x + B.x + C.x) / 3, (A.y + B.y + C.y) / 3};
    const int turn = detail::orient2d(A, B, C);
    for (std::uint32_t q = 0; q < P.size(); ++q) {
      if (q == t[0] || q == t[1] || q == t[2]) continue;
      if (detail::incircle(A, B, C, P[q]) * turn <= 0) continue;  // not strictly inside
      if (!blocked(centroid, q)) ++bad;
    }
  }
  return bad;
}

}  // namespace

TEST_CASE("curves embedded in a plane patch are edges of its constrained Delaunay triangulation",
          "[embedded][plane]") {
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    for (int grid : {6, 13, 29}) {
      INFO("seed " << seed << ", grid " << grid);
      const Model m = square_with_chains(4, kChains, grid, 0.02, seed);
      const MeshResult r = mesh(m);
      const ValidationReport v = validate(m, r);
      CHECK(v.ok());
      CHECK(v.n_missing_constraints == 0);
      CHECK(v.n_delaunay_violations == 0);
      CHECK(v.n_lost_points == 0);
      // Euler: a polygon with n points, b of them on its boundary, has 2n - b - 2 triangles.
      CHECK(r.triangles.size() == 2 * m.n_points() - 12 - 2);
      if (grid <= 13) CHECK(brute_force_cdt_violations(m, r) == 0);
      const auto edges = inner_edges(r);
      for (const auto& c : m.curves)
        if (&c != &m.curves[0])
          for (std::size_t k = 0; k + 1 < c.points.size(); ++k)
            CHECK(edges.count({std::min(c.points[k], c.points[k + 1]), std::max(c.points[k], c.points[k + 1])}));
    }
  }
}

TEST_CASE("the certificate misses no constraint: the unconstrained mesh fails it", "[embedded][plane][validate]") {
  // Points just either side of the crack: the Delaunay triangulation joins them
  // across it, so without the constraint the crack's segments are no edges.
  Model m = square_with_chains(4, {{{1, 2, 0}, {3, 2, 0}}}, 8, 0.0, 5);
  for (double x : {1.5, 2.0, 2.5})
    for (double y : {1.97, 2.03}) {
      m.points.push_back({x, y, 0});
      m.owner.push_back(0);
    }
  Model free = m;
  free.patches[0].embedded.clear();
  const MeshResult unconstrained = mesh(free);
  const ValidationReport v = validate(m, unconstrained);
  CHECK(v.n_missing_constraints == 1);
  CHECK(!v.ok());
  CHECK(describe_failures(v).find("1 missing embedded segments") != std::string::npos);
  const MeshResult constrained = mesh(m);
  CHECK(validate(m, constrained).ok());
  // The brute-force oracle: the constrained mesh passes with the crack as a wall,
  // and fails without it (the points across the crack lie in its triangles'
  // circles and are then visible), so the oracle can tell the two apart.
  CHECK(brute_force_cdt_violations(m, constrained) == 0);
  CHECK(brute_force_cdt_violations(free, constrained) > 0);
}

TEST_CASE("embedded curves survive MPC write and read", "[embedded][io][mpc]") {
  const Model m = square_with_chains(4, kChains, 6, 0.05, 3);
  test::TempDir dir;
  write_mpc(dir.at("m.mpc"), m);
  const Model back = read_model(dir.at("m.mpc"));
  REQUIRE(back.patches.size() == 1);
  CHECK(back.patches[0].embedded == m.patches[0].embedded);
  CHECK(mesh(back).triangles == mesh(m).triangles);
}

TEST_CASE("bad constraints are InputErrors naming both parts", "[embedded][plane][input]") {
  auto error_of = [](const Model& m) -> std::string {
    try {
      mesh(m);
    } catch (const InputError& e) {
      return e.what();
    }
    return "no error";
  };
  // Two chains that cross.
  const Model crossing = square_with_chains(4, {{{1, 1, 0}, {3, 3, 0}}, {{1, 3, 0}, {3, 1, 0}}}, 4, 0.3, 1);
  CHECK(error_of(crossing).find("embedded segment") != std::string::npos);
  CHECK(error_of(crossing).find("intersect") != std::string::npos);
  // A chain through an interior point.
  Model through = square_with_chains(4, {{{1, 2, 0}, {3, 2, 0}}}, 4, 0.3, 1);
  through.points.push_back({2, 2, 0});
  through.owner.push_back(0);
  CHECK(error_of(through).find("passes through point") != std::string::npos);
  // A chain leaving the domain.
  const Model outside = square_with_chains(4, {{{2, 2, 0}, {5, 2, 0}}}, 4, 0.3, 1);
  CHECK(error_of(outside).find("intersect") != std::string::npos);
  // A curve both embedded and bounding the patch.
  Model bounding = square_with_chains(4, {}, 4, 0.3, 1);
  bounding.patches[0].embedded.push_back(0);
  CHECK(error_of(bounding).find("bounds a patch") != std::string::npos);
}

TEST_CASE("Theorem 5 with constraints: Algorithm 3 on a tilted plane gives the constrained Delaunay triangles",
          "[embedded][surface][plane]") {
  // The same domain turned out of z = 0 goes through the surface mesher, whose
  // embedded curves are walls the front reaches and runs along; on a plane in
  // general position it must give Algorithm 2's triangles exactly.
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    for (int grid : {7, 17}) {
      INFO("seed " << seed << ", grid " << grid);
      const Model flat = square_with_chains(4, kChains, grid, 0.05, seed);
      Model tilted = flat;
      const double a = 0.3 + 0.1 * seed, b = -0.7, c = 0.2 * seed;
      for (auto& p : tilted.points) {
        const double x = p.x, y = p.y * std::cos(a), z = p.y * std::sin(a);
        const double x2 = x * std::cos(b) + z * std::sin(b), z2 = -x * std::sin(b) + z * std::cos(b);
        p = {x2 * std::cos(c) - y * std::sin(c) + 10, x2 * std::sin(c) + y * std::cos(c) - 3, z2 + 5};
      }
      const MeshResult expected = mesh(flat);
      const MeshResult got = mesh(tilted);
      const ValidationReport v = validate(tilted, got);
      CHECK(v.ok());
      CHECK(v.n_missing_constraints == 0);
      auto canonical = [](const MeshResult& r) {
        std::set<std::array<std::uint32_t, 3>> s;
        for (auto t : r.triangles) {
          std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
          s.insert(t);
        }
        return s;
      };
      CHECK(canonical(got) == canonical(expected));
    }
  }
}
