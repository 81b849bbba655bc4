// core/point_grid.h (PointGrid3, the surface mesher's cube grid) and
// core/plane_grid.h (PlaneGrid, the plane mesher's square grid) against brute
// force over every point: the order build() promises, the ball / disk queries
// (exactly the points of the strict test, or a refusal only when the ball is too
// big; the cold callers' wide query too), and PointGrid3::nearest() (the k
// nearest with the documented tie rule, the same list as the k-d tree's). Clouds: uniform, clustered, repeated points,
// lattices with points exactly on cell faces, a 1e6 offset, tiny spacing, a flat
// cloud, points before the origin and past the grid's clamp.
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <set>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "core/plane_grid.h"
#include "core/point_grid.h"
#include "core/spatial_index.h"
#include "brute_force.h"
#include "test_models.h"

using namespace sdmesh;
using namespace sdmesh::detail;
using namespace sdmesh::test;

namespace {

// The cube coordinate of v along one axis, clamped to [0, 2e6] (the header's rule).
std::uint64_t cube_coord(double v, double o, double cell) {
  const double t = (v - o) / cell;
  if (!(t >= 0)) return 0;
  if (t >= 2e6) return 2000000;
  return static_cast<std::uint64_t>(std::floor(t));
}

std::array<std::uint64_t, 3> cube_of(const Vec3& p, const Vec3& o, double cell) {
  return {cube_coord(p.x, o.x, cell), cube_coord(p.y, o.y, cell), cube_coord(p.z, o.z, cell)};
}

// Morton code, bit by bit, of a cube with its axes in the order `axes` (the
// first axis at the highest bit of each triple).
std::uint64_t morton(const std::array<std::uint64_t, 3>& c, const std::array<int, 3>& axes) {
  std::uint64_t code = 0;
  for (int bit = 20; bit >= 0; --bit)
    for (int a = 0; a < 3; ++a) code = code << 1 | ((c[axes[a]] >> bit) & 1);
  return code;
}

struct Cloud3 {
  std::string name;
  std::vector<Vec3> points;
  Vec3 origin;
  double cell;
  // Whether most queries should be answered, not declined (a grid whose cubes are
  // below its rounding margin, 1e-9 of the coordinates, declines nearly all).
  bool expect_answers = true;
  bool expect_nearest = true;  // and nearest() answer where the ties allow (lattices tie everywhere)
};

// build(): a permutation; the points of a cube together, in their given order;
// the cubes along a Morton curve (of some axis order: the header names none).
void check_order(const Cloud3& cl, const std::vector<std::uint32_t>& new_to_old) {
  REQUIRE(is_permutation_of_n(new_to_old, cl.points.size()));
  std::set<std::array<std::uint64_t, 3>> finished;
  for (std::size_t i = 0; i < new_to_old.size(); ++i) {
    const auto c = cube_of(cl.points[new_to_old[i]], cl.origin, cl.cell);
    if (i == 0) continue;
    const auto prev = cube_of(cl.points[new_to_old[i - 1]], cl.origin, cl.cell);
    if (c == prev) {
      REQUIRE(new_to_old[i - 1] < new_to_old[i]);  // given order within a cube
    } else {
      finished.insert(prev);
      REQUIRE(finished.count(c) == 0);  // a cube's points in one run
    }
  }
  bool some_curve = false;
  std::array<int, 3> axes = {0, 1, 2};
  do {
    bool sorted = true;
    for (std::size_t i = 1; i < new_to_old.size() && sorted; ++i)
      sorted = morton(cube_of(cl.points[new_to_old[i - 1]], cl.origin, cl.cell), axes) <=
               morton(cube_of(cl.points[new_to_old[i]], cl.origin, cl.cell), axes);
    some_curve = some_curve || sorted;
  } while (std::next_permutation(axes.begin(), axes.end()));
  REQUIRE(some_curve);
}

// The cubes a ball of radius r spans, widened beyond the grid's own margin.
double cubes_spanned(const Cloud3& cl, const Vec3& c, double r) {
  const double w = r * (1 + 1e-6) + 1e-6 * (std::abs(c.x) + std::abs(c.y) + std::abs(c.z)) + 1e-290;
  const auto lo = cube_of({c.x - w, c.y - w, c.z - w}, cl.origin, cl.cell);
  const auto hi = cube_of({c.x + w, c.y + w, c.z + w}, cl.origin, cl.cell);
  return static_cast<double>(hi[0] - lo[0] + 1) * static_cast<double>(hi[1] - lo[1] + 1) *
         static_cast<double>(hi[2] - lo[2] + 1);
}

// Whether a ball of radius r (widened beyond the grid's own margin) spans more
// cubes or holds more points in its cubes than the grid takes on.
bool too_big(const std::vector<Vec3>& pts, const Cloud3& cl, const Vec3& c, double r) {
  const double w = r * (1 + 1e-6) + 1e-6 * (std::abs(c.x) + std::abs(c.y) + std::abs(c.z)) + 1e-290;
  const auto lo = cube_of({c.x - w, c.y - w, c.z - w}, cl.origin, cl.cell);
  const auto hi = cube_of({c.x + w, c.y + w, c.z + w}, cl.origin, cl.cell);
  if (cubes_spanned(cl, c, r) > PointGrid3::kMaxCells) return true;
  std::uint32_t n = 0;
  for (const Vec3& p : pts) {
    const auto q = cube_of(p, cl.origin, cl.cell);
    n += q[0] >= lo[0] && q[0] <= hi[0] && q[1] >= lo[1] && q[1] <= hi[1] && q[2] >= lo[2] && q[2] <= hi[2];
  }
  return n > PointGrid3::kMaxPoints;
}

// The kept points (ignored(q) false) of a nearest-first list.
template <class Ignored>
std::vector<std::uint32_t> kept(const std::vector<std::uint32_t>& list, Ignored&& ignored) {
  std::vector<std::uint32_t> out;
  for (const std::uint32_t q : list)
    if (!ignored(q)) out.push_back(q);
  return out;
}

// The header's condition for a unique answer: among the k nearest, each run of
// equal distances holds at most one kept point, and a run across the k-th place
// none. by_dist: every point, sorted by distance.
template <class Ignored>
bool ties_allow(const std::vector<std::pair<double, std::uint32_t>>& by_dist, std::size_t k, Ignored&& ignored) {
  for (std::size_t i = 0; i < k;) {
    std::size_t j = i, n_kept = 0;
    for (; j < k && by_dist[j].first == by_dist[i].first; ++j) n_kept += ignored(by_dist[j].second) ? 0 : 1;
    if (n_kept > 1) return false;
    i = j;
  }
  if (k < by_dist.size() && by_dist[k].first == by_dist[k - 1].first)
    for (const auto& d : by_dist)
      if (d.first == by_dist[k - 1].first && !ignored(d.second)) return false;
  return true;
}

void check_cloud3(const Cloud3& cl, std::uint64_t seed) {
  CAPTURE(cl.name);
  PointGrid3 grid;
  const std::vector<std::uint32_t> new_to_old = grid.build(cl.points, cl.origin, cl.cell);
  check_order(cl, new_to_old);
  std::vector<Vec3> pts(cl.points.size());
  for (std::size_t i = 0; i < pts.size(); ++i) pts[i] = cl.points[new_to_old[i]];
  grid.attach(pts);
  PointIndex3 tree(pts);
  const std::size_t n = pts.size();
  Vec3 lo = pts[0], hi = pts[0];
  for (const Vec3& p : pts) {
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
  }
  const double size = std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z, cl.cell});
  test::Rng rng(seed);
  auto centre = [&](int q) {
    const Vec3& p = pts[rng.next() % n];
    switch (q % 4) {
      case 0: return p;  // on a point
      case 1: return Vec3{p.x + cl.cell * rng.uniform(-0.5, 0.5), p.y + cl.cell * rng.uniform(-0.5, 0.5),
                          p.z + cl.cell * rng.uniform(-0.5, 0.5)};
      case 2: return Vec3{lo.x + (hi.x - lo.x) * rng.uniform(), lo.y + (hi.y - lo.y) * rng.uniform(),
                          lo.z + (hi.z - lo.z) * rng.uniform()};
      default:  // anywhere around the box, outside too
        return Vec3{lo.x + size * rng.uniform(-0.3, 1.3), lo.y + size * rng.uniform(-0.3, 1.3),
                    lo.z + size * rng.uniform(-0.3, 1.3)};
    }
  };

  // Ball queries: exact, or declined (out untouched) only when too big.
  int n_answered = 0;
  const int n_radius = 300;
  for (int q = 0; q < n_radius; ++q) {
    const Vec3 c = centre(q);
    double r = cl.cell * std::pow(10.0, rng.uniform(-3, 0.4));
    if (q % 5 == 0) r = exact_radius(dist2(c, pts[rng.next() % n]));  // a point exactly on the sphere
    if (q % 7 == 0) r = cl.cell * static_cast<double>(1 + rng.next() % 2);  // a whole number of cells
    CAPTURE(q, c.x, c.y, c.z, r);
    // A query appends the ball's points after what out held, or declines and leaves
    // out as it was; returns whether it answered.
    auto check_query = [&](auto&& query) {
      std::vector<std::uint32_t> out = {0xdeadbeefu};
      if (!query(out)) {
        REQUIRE(out == std::vector<std::uint32_t>{0xdeadbeefu});
        return false;
      }
      REQUIRE(out.front() == 0xdeadbeefu);
      out.erase(out.begin());
      std::sort(out.begin(), out.end());
      REQUIRE(out == brute_ball(pts, c, r));
      return true;
    };
    if (check_query([&](std::vector<std::uint32_t>& out) { return grid.radius_query(c, r, out); })) ++n_answered;
    else REQUIRE(too_big(pts, cl, c, r));
    // The cold callers' query: the same points, declined only past kMaxRingCubes.
    if (!check_query([&](std::vector<std::uint32_t>& out) { return grid.wide_radius_query(c, r, out); }))
      REQUIRE(cubes_spanned(cl, c, r) > PointGrid3::kMaxRingCubes);
  }
  CAPTURE(n_answered);
  if (cl.expect_answers) CHECK(n_answered >= n_radius / 4);

  // Nearest queries, with nothing ignored, a random third ignored, and (as the
  // surface mesher does) the repeats of a point and the point at the centre.
  std::vector<std::uint32_t> first_copy(n);  // the first point with the same coordinates
  {
    std::vector<std::uint32_t> by_xyz(n);
    for (std::uint32_t i = 0; i < n; ++i) by_xyz[i] = i;
    auto less = [&](std::uint32_t a, std::uint32_t b) {
      return std::tie(pts[a].x, pts[a].y, pts[a].z, a) < std::tie(pts[b].x, pts[b].y, pts[b].z, b);
    };
    std::sort(by_xyz.begin(), by_xyz.end(), less);
    for (std::size_t i = 0; i < n; ++i) {
      const std::uint32_t v = by_xyz[i];
      const std::uint32_t prev = i > 0 ? by_xyz[i - 1] : v;
      const bool same = i > 0 && pts[prev].x == pts[v].x && pts[prev].y == pts[v].y && pts[prev].z == pts[v].z;
      first_copy[v] = same ? first_copy[prev] : v;
    }
  }
  int n_unique = 0, n_found = 0;
  std::vector<std::pair<double, std::uint32_t>> by_dist(n);
  for (int q = 0; q < 300; ++q) {
    const std::uint32_t at = static_cast<std::uint32_t>(rng.next() % n);
    const int mode = q % 3;
    const Vec3 c = mode != 1 ? pts[at] : centre(q);
    const std::size_t k_choices[] = {1, 2, 3, 5, 8, 16, 40, n / 4 + 1, n + 3};
    std::size_t k = k_choices[rng.next() % 9 == 0 ? 7 + rng.next() % 2 : rng.next() % 7];
    // Repeats skipped: k a multiple of 3 keeps a point's three copies on one side
    // of the k-th place in the cloud of triples.
    if (mode == 2) k = 3 * (1 + rng.next() % 12);
    const std::uint64_t salt = rng.next();
    auto ignored = [&](std::uint32_t v) {
      switch (mode) {
        case 0: return false;
        case 1: return ((v * 0x9E3779B97F4A7C15ull ^ salt) >> 40) % 3 == 0;
        default: return first_copy[v] != v || v == at;
      }
    };
    CAPTURE(q, c.x, c.y, c.z, k, mode);
    for (std::uint32_t i = 0; i < n; ++i) by_dist[i] = {dist2(c, pts[i]), i};
    const std::size_t kk = std::min(k, n);
    // The kk + 1 nearest sorted (the rest follow in any order).
    std::partial_sort(by_dist.begin(), by_dist.begin() + static_cast<std::ptrdiff_t>(std::min(kk + 1, n)), by_dist.end());
    const bool unique = ties_allow(by_dist, kk, ignored);
    std::vector<std::uint32_t> out = {0xdeadbeefu};
    const bool ok = grid.nearest(c, k, out, ignored);
    n_unique += unique;
    if (!ok) {
      REQUIRE(out.empty());
      continue;
    }
    ++n_found;
    REQUIRE(unique);
    REQUIRE(out.size() == kk);
    REQUIRE(std::set<std::uint32_t>(out.begin(), out.end()).size() == kk);
    std::size_t i = 0;  // nearest first, the k smallest distances: the first place they differ
    while (i < kk && dist2(c, pts[out[i]]) == by_dist[i].first) ++i;
    CAPTURE(i);
    REQUIRE(i == kk);
    std::vector<std::uint32_t> brute_list(kk);
    for (std::size_t i = 0; i < kk; ++i) brute_list[i] = by_dist[i].second;
    REQUIRE(kept(out, ignored) == kept(brute_list, ignored));
    std::vector<std::uint32_t> from_tree;
    tree.nearest(c, k, from_tree);
    REQUIRE(kept(out, ignored) == kept(from_tree, ignored));
  }
  CAPTURE(n_unique, n_found);
  if (cl.expect_answers && cl.expect_nearest) CHECK(n_found >= n_unique * 3 / 4);  // queries off the grid (outside) decline
}

}  // namespace

TEST_CASE("point grid: ball and nearest queries equal brute force on many clouds", "[core][grid]") {
  test::Rng rng(12100);
  auto uniform = [&](int n, Vec3 o, double s) {
    std::vector<Vec3> p;
    for (int i = 0; i < n; ++i) p.push_back({o.x + s * rng.uniform(), o.y + s * rng.uniform(), o.z + s * rng.uniform()});
    return p;
  };
  std::vector<Cloud3> clouds;
  clouds.push_back({"uniform", uniform(2000, {0, 0, 0}, 1), {0, 0, 0}, 1.0 / 12});
  {
    std::vector<Vec3> p = uniform(400, {0, 0, 0}, 1);
    for (int c = 0; c < 5; ++c) {
      const Vec3 m{rng.uniform(), rng.uniform(), rng.uniform()};
      for (int i = 0; i < 320; ++i)
        p.push_back({m.x + 0.01 * rng.uniform(-1, 1), m.y + 0.01 * rng.uniform(-1, 1), m.z + 0.01 * rng.uniform(-1, 1)});
    }
    clouds.push_back({"clustered", p, {0, 0, 0}, 0.05});
  }
  {
    const std::vector<Vec3> once = uniform(600, {0, 0, 0}, 1);
    std::vector<Vec3> p;
    for (int copy = 0; copy < 3; ++copy) p.insert(p.end(), once.begin(), once.end());
    clouds.push_back({"every point three times", p, {0, 0, 0}, 0.1});
  }
  {
    // Points on cube faces: i / 8 is exact, so is the cube number i.
    std::vector<Vec3> p, q;
    for (int i = 0; i < 12; ++i)
      for (int j = 0; j < 12; ++j)
        for (int l = 0; l < 12; ++l) {
          p.push_back({i * 0.125, j * 0.125, l * 0.125});
          q.push_back({i * 0.1, j * 0.1, l * 0.1});
        }
    clouds.push_back({"lattice on cube faces", p, {0, 0, 0}, 0.125, true, false});
    clouds.push_back({"lattice near cube faces", q, {0, 0, 0}, 0.1, true, false});
  }
  clouds.push_back({"offset 1e6", uniform(2000, {1e6, -1e6, 1e6}, 1), {1e6, -1e6, 1e6}, 1.0 / 12});
  clouds.push_back({"tiny coordinates", uniform(2000, {0, 0, 0}, 1e-9), {0, 0, 0}, 1e-9 / 12});
  clouds.push_back({"spacing 1e-7 at 1", uniform(2000, {1, 1, 1}, 1e-6), {1, 1, 1}, 1e-6 / 12});
  clouds.push_back({"spacing 1e-10 at 1", uniform(2000, {1, 1, 1}, 1e-9), {1, 1, 1}, 1e-9 / 12, false});
  {
    std::vector<Vec3> p;
    for (int i = 0; i < 2000; ++i) p.push_back({rng.uniform(), rng.uniform(), 3.0});
    clouds.push_back({"flat", p, {0, 0, 3.0}, 1.0 / 40});
  }
  clouds.push_back({"points before the origin", uniform(2000, {0, 0, 0}, 1), {0.3, 0.3, 0.3}, 1.0 / 12, true, false});
  // 1e7 cubes a side: most points clamp to cube 2e6 (nearest() declines there).
  clouds.push_back({"past the clamp", uniform(1500, {0, 0, 0}, 1), {0, 0, 0}, 1e-7, false});
  for (std::size_t i = 0; i < clouds.size(); ++i) check_cloud3(clouds[i], 12200 + i);
}

TEST_CASE("point grid: one point, two points, and k of zero", "[core][grid]") {
  for (const auto& pts0 : {std::vector<Vec3>{{0.5, 0.5, 0.5}}, std::vector<Vec3>{{0, 0, 0}, {1, 1, 1}}}) {
    PointGrid3 grid;
    const auto order = grid.build(pts0, {0, 0, 0}, 0.25);
    std::vector<Vec3> pts;
    for (const std::uint32_t i : order) pts.push_back(pts0[i]);
    grid.attach(pts);
    std::vector<std::uint32_t> out = {7};
    CHECK(grid.nearest({0.1, 0.1, 0.1}, 0, out, [](std::uint32_t) { return false; }));
    CHECK(out.empty());
    REQUIRE(grid.nearest({0.1, 0.1, 0.1}, 5, out, [](std::uint32_t) { return false; }));
    REQUIRE(out.size() == pts.size());
    CHECK(dist2({0.1, 0.1, 0.1}, pts[out[0]]) <= dist2({0.1, 0.1, 0.1}, pts[out.back()]));
    out.clear();
    REQUIRE(grid.radius_query({0.5, 0.5, 0.5}, 0.1, out));
    CHECK(out == brute_ball(pts, {0.5, 0.5, 0.5}, 0.1));
  }
}

namespace {

// build(): a permutation; cells partition the points, each cell's points in their
// given order; disk queries exactly the brute-force set.
void check_plane(const std::string& name, const std::vector<Vec2>& given, std::uint64_t seed) {
  CAPTURE(name);
  PlaneGrid grid;
  const std::vector<std::uint32_t> order = grid.build(given);
  REQUIRE(is_permutation_of_n(order, given.size()));
  REQUIRE(grid.cell_begin(0) == 0);
  REQUIRE(grid.cell_begin(grid.n_cells()) == given.size());
  bool cells_ok = true;
  for (std::size_t c = 0; c < grid.n_cells(); ++c) {
    cells_ok = cells_ok && grid.cell_begin(c) <= grid.cell_begin(c + 1);
    for (std::uint32_t i = grid.cell_begin(c) + 1; i < grid.cell_begin(c + 1); ++i) cells_ok = cells_ok && order[i - 1] < order[i];
  }
  REQUIRE(cells_ok);
  std::vector<Vec2> pts(given.size());
  for (std::size_t i = 0; i < pts.size(); ++i) pts[i] = given[order[i]];
  grid.attach(pts);
  if (pts.empty()) {
    std::vector<std::uint32_t> out;
    grid.radius_query({0, 0}, 1, out);
    CHECK(out.empty());
    return;
  }
  double x0 = pts[0].x, x1 = x0, y0 = pts[0].y, y1 = y0;
  for (const Vec2& p : pts) x0 = std::min(x0, p.x), x1 = std::max(x1, p.x), y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
  const double size = std::max({x1 - x0, y1 - y0, 1e-300});
  test::Rng rng(seed);
  for (int q = 0; q < 300; ++q) {
    const Vec2& p = pts[rng.next() % pts.size()];
    Vec2 c = p;
    if (q % 3 == 1) c = {p.x + size * rng.uniform(-0.02, 0.02), p.y + size * rng.uniform(-0.02, 0.02)};
    if (q % 3 == 2) c = {x0 + size * rng.uniform(-0.3, 1.3), y0 + size * rng.uniform(-0.3, 1.3)};
    double r = size * std::pow(10.0, rng.uniform(-4, 0.3));
    if (q % 4 == 0) {  // through a point exactly
      const Vec2& o = pts[rng.next() % pts.size()];
      r = exact_radius((c.x - o.x) * (c.x - o.x) + (c.y - o.y) * (c.y - o.y));
    }
    CAPTURE(q, c.x, c.y, r);
    std::vector<std::uint32_t> out;
    grid.radius_query(c, r, out);
    std::sort(out.begin(), out.end());
    REQUIRE(out == brute_ball(pts, c, r));
  }
}

}  // namespace

TEST_CASE("plane grid: disk queries equal brute force on repeated, clustered and lattice points", "[core][grid]") {
  test::Rng rng(12300);
  std::vector<Vec2> repeated, clustered, lattice8, lattice10, collinear, vertical;
  for (int i = 0; i < 700; ++i) repeated.push_back({rng.uniform(), rng.uniform()});
  for (int copy = 0; copy < 2; ++copy) repeated.insert(repeated.end(), repeated.begin(), repeated.begin() + 700);
  for (int i = 0; i < 300; ++i) clustered.push_back({rng.uniform(), rng.uniform()});
  for (int c = 0; c < 4; ++c) {
    const double mx = rng.uniform(), my = rng.uniform();
    for (int i = 0; i < 400; ++i) clustered.push_back({mx + 1e-3 * rng.uniform(-1, 1), my + 1e-3 * rng.uniform(-1, 1)});
  }
  // 41 x 41 lattices over [0, 5] x [0, 5] (about one point per cell; with i / 8
  // the cell faces may fall on points).
  for (int i = 0; i <= 40; ++i)
    for (int j = 0; j <= 40; ++j) {
      lattice8.push_back({i * 0.125, j * 0.125});
      lattice10.push_back({i * 0.1, j * 0.1});
    }
  for (int i = 0; i < 1000; ++i) collinear.push_back({rng.uniform(), 0.25});
  for (int i = 0; i < 1000; ++i) vertical.push_back({1e6, 1e6 + rng.uniform()});
  check_plane("repeated three times", repeated, 1);
  check_plane("clustered", clustered, 2);
  check_plane("lattice on i / 8", lattice8, 3);
  check_plane("lattice on i / 10", lattice10, 4);
  check_plane("exactly collinear", collinear, 5);
  check_plane("vertical line at 1e6", vertical, 6);
  check_plane("one point repeated", std::vector<Vec2>(50, Vec2{0.3, -0.7}), 7);
  check_plane("no points", {}, 8);
}
