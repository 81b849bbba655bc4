// Algorithm 2 end to end: every result must be the constrained Delaunay
// triangulation (Theorem 4), checked by the library's independent validator.
#include <catch2/catch.hpp>

#include <algorithm>
#include <atomic>
#include <set>

#include <sdmesh/error.h>
#include <sdmesh/generate.h>
#include <sdmesh/mesh.h>
#include <sdmesh/validate.h>

#include "test_models.h"
#include "core/plane_mesher.h"
#include "patches/plane_domain.h"
#include "patches/prepared_model.h"

using namespace sdmesh;
using sdmesh::test::XY;

namespace {

void require_cdt(const Model& m, const MeshResult& r) {
  const ValidationReport v = validate(m, r);
  std::string first = v.messages.empty() ? "" : v.messages.front();
  CAPTURE(v.n_lost_points, v.n_bad_orientation, v.n_missing_boundary, v.n_nonmanifold_edges,
          v.n_open_interior_edges, v.n_delaunay_violations, v.area_mesh, v.area_domain, first);
  REQUIRE(v.ok());
}

std::set<std::array<std::uint32_t, 3>> canonical(const MeshResult& r,
                                                 const std::vector<std::uint32_t>* relabel = nullptr) {
  std::set<std::array<std::uint32_t, 3>> s;
  for (auto t : r.triangles) {
    if (relabel)
      for (auto& v : t) v = (*relabel)[v];
    std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
    s.insert(t);
  }
  return s;
}

}  // namespace

TEST_CASE("random domains with holes give the constrained Delaunay triangulation", "[plane]") {
  int skipped = 0, meshed = 0;
  for (std::uint64_t seed = 1; seed <= 300; ++seed) {
    CAPTURE(seed);
    const double snap = seed % 3 == 0 ? 1.0 / 64 : (seed % 3 == 1 ? 0.0 : 1.0 / 512);
    const int n = 20 + static_cast<int>((seed * 7919) % 600);
    const Model m = test::random_domain(seed, n, snap);
    MeshResult r;
    try {
      r = mesh(m);
    } catch (const InputError& e) {
      // Snapping can make a random hole degenerate; unsnapped inputs never are.
      CAPTURE(e.what());
      REQUIRE(snap > 0);
      ++skipped;
      continue;
    }
    require_cdt(m, r);
    ++meshed;
  }
  CHECK(skipped < 40);
  CHECK(meshed > 250);
}

TEST_CASE("co-circular square and hexagonal lattices", "[plane][degenerate]") {
  for (int n : {1, 2, 3, 7, 40}) {
    for (double h : {1.0, 0.1, 1e-6, 1e6}) {
      CAPTURE(n, h);
      const Model sq = generate_square_lattice(n, h);
      const MeshResult rs = mesh(sq);
      require_cdt(sq, rs);
      CHECK(rs.triangles.size() == static_cast<std::size_t>(2 * n * n));
      const Model hex = generate_hex_lattice(n, h);
      const MeshResult rh = mesh(hex);
      require_cdt(hex, rh);
      CHECK(rh.triangles.size() == static_cast<std::size_t>(6 * n * n));
    }
  }
}

TEST_CASE("lattice translated far from the origin", "[plane][degenerate]") {
  Model m = generate_square_lattice(30, 0.25);
  for (auto& p : m.points) p.x += 1e6, p.y -= 3e6;
  const MeshResult r = mesh(m);
  require_cdt(m, r);
  CHECK(r.triangles.size() == 2u * 30 * 30);
}

TEST_CASE("regular polygons: every point co-circular", "[plane][degenerate]") {
  for (int k : {4, 5, 6, 8, 12, 17, 32, 64}) {
    CAPTURE(k);
    std::vector<XY> poly;
    for (int i = 0; i < k; ++i) poly.push_back({std::cos(2 * M_PI * i / k), std::sin(2 * M_PI * i / k)});
    const Model m = test::plane_model({poly}, {});
    const MeshResult r = mesh(m);
    require_cdt(m, r);
    CHECK(r.triangles.size() == static_cast<std::size_t>(k - 2));
  }
  // Integer points on the circle x^2 + y^2 = 25 with the centre as an interior point.
  const Model m = test::plane_model(
      {{{5, 0}, {4, 3}, {3, 4}, {0, 5}, {-3, 4}, {-4, 3}, {-5, 0}, {-4, -3}, {-3, -4}, {0, -5},
        {3, -4}, {4, -3}}},
      {{0, 0}, {1, 1}});
  require_cdt(m, mesh(m));
}

TEST_CASE("long collinear runs along the boundary", "[plane][degenerate]") {
  // A 1 x 0.02 strip with 200 points on each long side and a row of interior points.
  std::vector<XY> loop;
  for (int i = 0; i <= 200; ++i) loop.push_back({i / 200.0, 0});
  for (int i = 200; i >= 0; --i) loop.push_back({i / 200.0, 0.02});
  std::vector<XY> in;
  for (int i = 1; i < 200; i += 3) in.push_back({i / 200.0 + 0.001, 0.01});
  const Model m = test::plane_model({loop}, in);
  require_cdt(m, mesh(m));
  // An L-shaped domain whose sides are long collinear runs, lattice inside.
  std::vector<XY> l;
  for (int i = 0; i < 20; ++i) l.push_back({double(i), 0});
  for (int i = 0; i < 10; ++i) l.push_back({20, double(i)});
  for (int i = 20; i > 10; --i) l.push_back({double(i), 10});
  for (int i = 10; i < 20; ++i) l.push_back({10, double(i)});
  for (int i = 10; i > 0; --i) l.push_back({double(i), 20});
  for (int i = 20; i > 0; --i) l.push_back({0, double(i)});
  std::vector<XY> pts;
  for (int x = 1; x < 20; ++x)
    for (int y = 1; y < 20; ++y)
      if (x < 10 || y < 10) pts.push_back({double(x), double(y)});
  const Model lm = test::plane_model({l}, pts);
  const MeshResult r = mesh(lm);
  require_cdt(lm, r);
}

TEST_CASE("interior points very close to the boundary", "[plane][degenerate]") {
  for (double eps : {1e-3, 1e-7, 1e-11}) {
    CAPTURE(eps);
    std::vector<XY> sq = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    std::vector<XY> hole = {{0.4, 0.4}, {0.4, 0.6}, {0.6, 0.6}, {0.6, 0.4}};
    std::vector<XY> in;
    for (int i = 1; i < 10; ++i) {
      in.push_back({i / 10.0, eps});            // just above the bottom side
      in.push_back({1 - eps, i / 10.0 + 0.01}); // just left of the right side
      in.push_back({0.4 - eps, 0.4 + i / 50.0}); // just outside the hole's left side
    }
    const Model m = test::plane_model({sq, hole}, in);
    require_cdt(m, mesh(m));
  }
}

TEST_CASE("long constraint segments with dense points behind them", "[plane]") {
  // A thin slot hole: its long sides separate points that would otherwise be
  // the best candidates (the crossing test must see segments with far endpoints).
  std::vector<XY> outer = {{0, 0}, {10, 0}, {10, 4}, {0, 4}};
  std::vector<XY> slot = {{1, 1.9}, {1, 2.1}, {9, 2.1}, {9, 1.9}};
  std::vector<XY> in;
  for (int i = 1; i < 100; ++i) {
    in.push_back({i / 10.0, 1.85});
    in.push_back({i / 10.0, 2.15});
    in.push_back({i / 10.0, 0.5});
    in.push_back({i / 10.0, 3.5});
  }
  const Model m = test::plane_model({outer, slot}, in);
  require_cdt(m, mesh(m));
}

TEST_CASE("plane-holes generator meshes to a valid CDT, deterministically", "[plane][parallel]") {
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    CAPTURE(seed);
    const Model m = generate_plane_holes(0.02, seed);
    const MeshResult a = mesh(m);
    require_cdt(m, a);
    Options two;
    two.threads = 2;
    const MeshResult b = mesh(m, two);
    REQUIRE(a.triangles == b.triangles);
  }
}

TEST_CASE("the result does not depend on the input order (non-degenerate input)", "[plane]") {
  for (std::uint64_t seed : {11u, 12u, 13u, 14u}) {
    CAPTURE(seed);
    const Model m = test::random_domain(seed * 1000 + 1, 400, 0.0);
    const MeshResult r = mesh(m);
    require_cdt(m, r);
    // Shuffle the interior points (loop points keep their places).
    Model s = m;
    std::vector<std::uint32_t> perm(m.n_points());
    for (std::uint32_t i = 0; i < perm.size(); ++i) perm[i] = i;
    std::uint32_t first_interior = 0;
    while (m.owner[first_interior] == -1) ++first_interior;
    test::Rng rng(seed);
    for (std::uint32_t i = static_cast<std::uint32_t>(perm.size()) - 1; i > first_interior; --i) {
      const std::uint32_t j = first_interior + rng.next() % (i - first_interior + 1);
      std::swap(perm[i], perm[j]);
    }
    // new point k is old point perm[k]
    for (std::uint32_t k = 0; k < perm.size(); ++k) s.points[k] = m.points[perm[k]];
    const MeshResult rs = mesh(s);
    require_cdt(s, rs);
    REQUIRE(canonical(r) == canonical(rs, &perm));
  }
}

TEST_CASE("mesh_plane counts the points its front places, and the count changes nothing", "[plane][progress]") {
  for (double rho : {0.05, 0.01}) {
    CAPTURE(rho);
    const Model m = generate_plane_holes(rho, 3);
    const detail::PreparedModel prepared = detail::prepare_model(m);
    const detail::PlaneProblem problem = detail::make_plane_patch(prepared, 0).problem;
    std::atomic<std::size_t> placed{0};
    const auto counted = detail::mesh_plane(problem, nullptr, nullptr, &placed);
    // Every point becomes a vertex, so the front meets each once.
    CHECK(placed.load() == problem.points.size());
    CHECK(counted == detail::mesh_plane(problem));
  }
}
