// core/spatial_index.h, the k-d trees over nanoflann, against brute force over
// every point. Radius queries: the header promises a floating-point test, "below
// radius", with callers inflating the radius where exactness matters; so the
// answer must lie within the exact strict set and hold every point clearly inside
// (closer than the radius less a relative 1e-9), each point once. k nearest: the
// header names no order among equal distances, so the answer's distances must be
// brute force's k smallest, nearest first, over distinct points (lattices and
// repeated points make many ties). reorder_to_tree() and leaf_order(): permutations
// that move the points as stated, after which queries answer in the new indices.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <set>
#include <string>
#include <vector>

#include "core/spatial_index.h"
#include "brute_force.h"
#include "test_models.h"

using namespace sdmesh;
using namespace sdmesh::detail;
using namespace sdmesh::test;

namespace {

double extent(const Vec2& c) { return std::abs(c.x) + std::abs(c.y); }
double extent(const Vec3& c) { return std::abs(c.x) + std::abs(c.y) + std::abs(c.z); }

// The radius query's promise for one centre and radius.
template <class Index, class P>
void check_radius(const Index& index, const std::vector<P>& pts, const P& c, double r) {
  CAPTURE(r);
  std::vector<std::uint32_t> out = {0xdeadbeefu};  // appended to, not cleared
  index.radius_query(c, r, out);
  REQUIRE(out.front() == 0xdeadbeefu);
  out.erase(out.begin());
  std::sort(out.begin(), out.end());
  REQUIRE(std::adjacent_find(out.begin(), out.end()) == out.end());
  const std::vector<std::uint32_t> outer = brute_ball(pts, c, r);
  const double inner_r = std::max(0.0, r - 1e-9 * (r + extent(c)));
  const std::vector<std::uint32_t> inner = brute_ball(pts, c, inner_r);
  REQUIRE(std::includes(outer.begin(), outer.end(), out.begin(), out.end()));
  REQUIRE(std::includes(out.begin(), out.end(), inner.begin(), inner.end()));
}

template <class P>
P bbox_point(const std::vector<P>& pts, bool max) {
  P b = pts[0];
  for (const P& p : pts) {
    b.x = max ? std::max(b.x, p.x) : std::min(b.x, p.x);
    b.y = max ? std::max(b.y, p.y) : std::min(b.y, p.y);
    if constexpr (sizeof(P) == sizeof(Vec3)) b.z = max ? std::max(b.z, p.z) : std::min(b.z, p.z);
  }
  return b;
}

void check_cloud2(const std::string& name, std::vector<Vec2> pts, std::uint64_t seed) {
  CAPTURE(name);
  const std::vector<Vec2> given = pts;
  PointIndex2 index(pts);
  const std::vector<std::uint32_t> new_to_old = index.reorder_to_tree(pts);
  REQUIRE(is_permutation_of_n(new_to_old, given.size()));
  bool moved = true;
  for (std::size_t i = 0; i < pts.size(); ++i)
    moved = moved && pts[i].x == given[new_to_old[i]].x && pts[i].y == given[new_to_old[i]].y;
  REQUIRE(moved);
  const Vec2 lo = bbox_point(pts, false), hi = bbox_point(pts, true);
  const double size = std::max({hi.x - lo.x, hi.y - lo.y, 1e-300});
  test::Rng rng(seed);
  for (int q = 0; q < 300; ++q) {
    const Vec2& p = pts[rng.next() % pts.size()];
    Vec2 c = p;
    if (q % 3 == 1) c = {p.x + size * rng.uniform(-0.01, 0.01), p.y + size * rng.uniform(-0.01, 0.01)};
    if (q % 3 == 2) c = {lo.x + size * rng.uniform(-0.3, 1.3), lo.y + size * rng.uniform(-0.3, 1.3)};
    double r = size * std::pow(10.0, rng.uniform(-4, 0.3));
    if (q % 4 == 0) r = exact_radius(dist2(c, pts[rng.next() % pts.size()]));
    CAPTURE(q, c.x, c.y);
    check_radius(index, pts, c, r);
  }
}

void check_cloud3(const std::string& name, std::vector<Vec3> pts, std::uint64_t seed) {
  CAPTURE(name);
  const std::vector<Vec3> given = pts;
  const std::size_t n = pts.size();
  {
    const PointIndex3 plain(given);
    REQUIRE(is_permutation_of_n(plain.leaf_order(), n));
  }
  PointIndex3 index(pts);
  const std::vector<std::uint32_t> leaves = index.leaf_order();
  const std::vector<std::uint32_t> new_to_old = index.reorder_to_tree(pts);
  REQUIRE(new_to_old == leaves);  // the leaf order is what reorder_to_tree applies
  bool moved = true;
  for (std::size_t i = 0; i < n; ++i)
    moved = moved && pts[i].x == given[new_to_old[i]].x && pts[i].y == given[new_to_old[i]].y &&
            pts[i].z == given[new_to_old[i]].z;
  REQUIRE(moved);
  const Vec3 lo = bbox_point(pts, false), hi = bbox_point(pts, true);
  const double size = std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z, 1e-300});
  test::Rng rng(seed);
  std::vector<double> d2(n);
  for (int q = 0; q < 300; ++q) {
    const Vec3& p = pts[rng.next() % n];
    Vec3 c = p;
    if (q % 3 == 1) c = {p.x + size * rng.uniform(-0.01, 0.01), p.y + size * rng.uniform(-0.01, 0.01), p.z};
    if (q % 3 == 2)
      c = {lo.x + size * rng.uniform(-0.3, 1.3), lo.y + size * rng.uniform(-0.3, 1.3),
           lo.z + size * rng.uniform(-0.3, 1.3)};
    double r = size * std::pow(10.0, rng.uniform(-4, 0.3));
    if (q % 4 == 0) r = exact_radius(dist2(c, pts[rng.next() % n]));
    CAPTURE(q, c.x, c.y, c.z);
    check_radius(index, pts, c, r);

    const std::size_t k_choices[] = {1, 2, 4, 6, 13, 32, n, n + 5};
    const std::size_t k = k_choices[rng.next() % 8];
    CAPTURE(k);
    std::vector<std::uint32_t> out = {0xdeadbeefu};  // cleared, not appended to
    index.nearest(c, k, out);
    const std::size_t kk = std::min(k, n);
    REQUIRE(out.size() == kk);
    REQUIRE(std::set<std::uint32_t>(out.begin(), out.end()).size() == kk);
    for (std::size_t i = 0; i < n; ++i) d2[i] = dist2(c, pts[i]);
    std::vector<double> want = d2;
    std::partial_sort(want.begin(), want.begin() + static_cast<std::ptrdiff_t>(kk), want.end());
    std::size_t i = 0;  // the first place where the distances differ
    while (i < kk && out[i] < n && d2[out[i]] == want[i]) ++i;
    CAPTURE(i);
    REQUIRE(i == kk);
  }
}

}  // namespace

TEST_CASE("k-d tree: 2D radius queries against brute force", "[core][kdtree]") {
  test::Rng rng(12400);
  std::vector<Vec2> uniform, lattice, repeated, clustered, far, tiny, line;
  for (int i = 0; i < 2000; ++i) uniform.push_back({rng.uniform(), rng.uniform()});
  for (int i = 0; i < 40; ++i)
    for (int j = 0; j < 40; ++j) lattice.push_back({i * 0.125, j * 0.125});
  for (int i = 0; i < 500; ++i) repeated.push_back({rng.uniform(), rng.uniform()});
  for (int c = 0; c < 3; ++c) repeated.insert(repeated.end(), repeated.begin(), repeated.begin() + 500);
  for (int c = 0; c < 4; ++c) {
    const double mx = rng.uniform(), my = rng.uniform();
    for (int i = 0; i < 400; ++i) clustered.push_back({mx + 1e-4 * rng.uniform(-1, 1), my + 1e-4 * rng.uniform(-1, 1)});
  }
  for (int i = 0; i < 2000; ++i) far.push_back({1e6 + rng.uniform(), 1e6 + rng.uniform()});
  for (int i = 0; i < 2000; ++i) tiny.push_back({1 + 1e-9 * rng.uniform(), 1 + 1e-9 * rng.uniform()});
  for (int i = 0; i < 1000; ++i) line.push_back({rng.uniform(), 0.5});
  check_cloud2("uniform", uniform, 1);
  check_cloud2("lattice", lattice, 2);
  check_cloud2("repeated four times", repeated, 3);
  check_cloud2("clustered", clustered, 4);
  check_cloud2("offset 1e6", far, 5);
  check_cloud2("tiny spacing", tiny, 6);
  check_cloud2("collinear", line, 7);
  check_cloud2("one point", {{0.25, 0.5}}, 8);
}

TEST_CASE("k-d tree: 3D radius and k-nearest queries against brute force, ties included", "[core][kdtree]") {
  test::Rng rng(12500);
  std::vector<Vec3> uniform, lattice, repeated, clustered, far, tiny, flat;
  for (int i = 0; i < 2000; ++i) uniform.push_back({rng.uniform(), rng.uniform(), rng.uniform()});
  for (int i = 0; i < 12; ++i)
    for (int j = 0; j < 12; ++j)
      for (int l = 0; l < 12; ++l) lattice.push_back({i * 0.125, j * 0.125, l * 0.125});
  for (int i = 0; i < 500; ++i) repeated.push_back({rng.uniform(), rng.uniform(), rng.uniform()});
  for (int c = 0; c < 2; ++c) repeated.insert(repeated.end(), repeated.begin(), repeated.begin() + 500);
  for (int c = 0; c < 4; ++c) {
    const Vec3 m{rng.uniform(), rng.uniform(), rng.uniform()};
    for (int i = 0; i < 400; ++i)
      clustered.push_back({m.x + 1e-4 * rng.uniform(-1, 1), m.y + 1e-4 * rng.uniform(-1, 1), m.z + 1e-4 * rng.uniform(-1, 1)});
  }
  for (int i = 0; i < 2000; ++i) far.push_back({1e6 + rng.uniform(), -1e6 + rng.uniform(), 1e6 + rng.uniform()});
  for (int i = 0; i < 2000; ++i) tiny.push_back({1e-9 * rng.uniform(), 1e-9 * rng.uniform(), 1e-9 * rng.uniform()});
  for (int i = 0; i < 2000; ++i) flat.push_back({rng.uniform(), rng.uniform(), -2.0});
  check_cloud3("uniform", uniform, 1);
  check_cloud3("lattice", lattice, 2);
  check_cloud3("repeated three times", repeated, 3);
  check_cloud3("clustered", clustered, 4);
  check_cloud3("offset 1e6", far, 5);
  check_cloud3("tiny coordinates", tiny, 6);
  check_cloud3("flat", flat, 7);
  check_cloud3("one point", {{0.25, 0.5, 0.75}}, 8);
  check_cloud3("one point repeated", std::vector<Vec3>(40, Vec3{0.25, 0.5, 0.75}), 9);
}

TEST_CASE("k-d tree: an empty index answers nothing", "[core][kdtree]") {
  const std::vector<Vec2> none2;
  const std::vector<Vec3> none3;
  const PointIndex2 a(none2);
  const PointIndex3 b(none3);
  std::vector<std::uint32_t> out;
  a.radius_query({0, 0}, 1, out);
  b.radius_query({0, 0, 0}, 1, out);
  CHECK(out.empty());
  out = {1, 2};
  b.nearest({0, 0, 0}, 3, out);
  CHECK(out.empty());
}
