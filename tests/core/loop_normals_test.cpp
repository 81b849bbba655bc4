// core/loop_normals.cpp: the normals the surface front starts from. On a plane
// patch every loop normal is the plane's (the side of the interior points), on a
// sphere cap it points away from the centre; the rule (the interior point nearest
// the segment, its foot on it; equal distances to the lower index) gives the same
// normals whatever order the ball queries list their points in; and the k-nearest
// query is asked only where there are no interior points.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/loop_normals.h"
#include "test_models.h"

using namespace sdmesh::detail;

namespace {

struct Patch {
  std::vector<Vec3> points;
  std::vector<std::uint8_t> on_loop;
  std::vector<std::uint32_t> loop;
};

// A (2m+1) x (2m+1) lattice on [-1, 1]^2 mapped by f, its border as the loop
// (counter-clockwise seen from +z), the rest interior: many interior points tie
// for the nearest to a loop segment.
template <class F>
Patch lattice(int m, F&& f) {
  Patch p;
  const int n = 2 * m + 1;
  auto id = [&](int i, int j) { return static_cast<std::uint32_t>(j * n + i); };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      p.points.push_back(f(-1.0 + 2.0 * i / (n - 1), -1.0 + 2.0 * j / (n - 1)));
      p.on_loop.push_back(i == 0 || j == 0 || i == n - 1 || j == n - 1);
    }
  for (int i = 0; i < n - 1; ++i) p.loop.push_back(id(i, 0));
  for (int j = 0; j < n - 1; ++j) p.loop.push_back(id(n - 1, j));
  for (int i = n - 1; i > 0; --i) p.loop.push_back(id(i, n - 1));
  for (int j = n - 1; j > 0; --j) p.loop.push_back(id(0, j));
  return p;
}

// Brute-force ball queries, listing the points in an order set by `order`.
PointsWithin brute_within(const std::vector<Vec3>& pts, int order) {
  return [&pts, order](const Vec3& c, double r, std::vector<std::uint32_t>& out) {
    const std::size_t from = out.size();
    for (std::uint32_t i = 0; i < pts.size(); ++i) {
      const Vec3 d = pts[i] - c;
      if (dot(d, d) < r * r) out.push_back(i);
    }
    if (order == 1) std::reverse(out.begin() + static_cast<std::ptrdiff_t>(from), out.end());
    if (order == 2) {
      sdmesh::test::Rng rng(out.size());
      for (std::size_t i = out.size(); i > from + 1; --i)
        std::swap(out[i - 1], out[from + rng.next() % (i - from)]);
    }
  };
}

std::vector<Vec3> normals_of(const Patch& p, int order, bool& asked_nearest) {
  asked_nearest = false;
  const NearestPoints nearest = [&](const Vec3&, std::size_t, std::vector<std::uint32_t>& out,
                                    const std::function<bool(std::uint32_t)>&) {
    asked_nearest = true;
    out.clear();
  };
  const LoopNormalInput in{p.points, p.on_loop, true, nullptr, nearest, brute_within(p.points, order)};
  return loop_normals(in, p.loop);
}

}  // namespace

TEST_CASE("loop normals: the plane's on a plane, outward on a sphere cap, whatever the query order",
          "[surface][normals]") {
  for (int m : {2, 5, 12}) {
    CAPTURE(m);
    // A plane patch, tilted: every normal is the plane's, on the interior's side.
    const Vec3 ex = normalized(Vec3{1, 0.2, 0.3}), ey0{0.1, 1, -0.2};
    const Vec3 ez = normalized(cross(ex, ey0)), ey = cross(ez, ex);
    const Patch flat = lattice(m, [&](double x, double y) { return Vec3{3, -1, 2} + x * ex + y * ey; });
    // A sphere cap of radius 2 about the origin, over the lattice.
    const Patch cap = lattice(m, [](double x, double y) {
      const double s = 0.6;
      const Vec3 d{s * x, s * y, 1};
      return (2.0 / norm(d)) * d;
    });
    for (int order : {0, 1, 2}) {
      CAPTURE(order);
      bool asked = false;
      const std::vector<Vec3> nf = normals_of(flat, order, asked);
      CHECK_FALSE(asked);
      REQUIRE(nf.size() == flat.loop.size());
      for (const Vec3& n : nf) CHECK(dot(n, ez) > 1 - 1e-12);
      const std::vector<Vec3> nc = normals_of(cap, order, asked);
      CHECK_FALSE(asked);
      for (std::size_t i = 0; i < cap.loop.size(); ++i) {
        const Vec3 mid = 0.5 * (cap.points[cap.loop[i]] + cap.points[(cap.loop[(i + 1) % cap.loop.size()])]);
        CHECK(dot(nc[i], normalized(mid)) > 0.5);
      }
      // The same normals, bit for bit, in any order.
      bool unused = false;
      const std::vector<Vec3> nf0 = normals_of(flat, 0, unused), nc0 = normals_of(cap, 0, unused);
      for (std::size_t i = 0; i < nf.size(); ++i) {
        CHECK(nf[i].x == nf0[i].x);
        CHECK(nf[i].y == nf0[i].y);
        CHECK(nf[i].z == nf0[i].z);
        CHECK(nc[i].x == nc0[i].x);
        CHECK(nc[i].y == nc0[i].y);
        CHECK(nc[i].z == nc0[i].z);
      }
    }
  }
}

TEST_CASE("loop normals: a patch without interior points asks the nearest points, and a segment too short "
          "for a length gets the loop's own normal", "[surface][normals]") {
  Patch p = lattice(1, [](double x, double y) { return Vec3{x, y, 0}; });
  // The lattice's centre point only: put it on the loop's list too (no interior).
  std::fill(p.on_loop.begin(), p.on_loop.end(), 1);
  bool asked = false;
  const NearestPoints nearest = [&](const Vec3&, std::size_t, std::vector<std::uint32_t>& out,
                                    const std::function<bool(std::uint32_t)>&) {
    asked = true;
    out.clear();
  };
  const LoopNormalInput none{p.points, p.on_loop, false, nullptr, nearest, brute_within(p.points, 0)};
  for (const Vec3& n : loop_normals(none, p.loop)) CHECK(n.z == Approx(1));
  CHECK(asked);
  // Two loop points 1e-320 apart: |AB| underflows; the call ends, with finite normals.
  Patch tiny = lattice(2, [](double x, double y) { return Vec3{x, y, 0}; });
  tiny.points[tiny.loop[1]] = tiny.points[tiny.loop[0]] + Vec3{1e-320, 0, 0};
  const LoopNormalInput in{tiny.points, tiny.on_loop, true, nullptr, nearest, brute_within(tiny.points, 0)};
  for (const Vec3& n : loop_normals(in, tiny.loop)) CHECK(std::isfinite(n.x + n.y + n.z));
}

TEST_CASE("loop normals: two interior points at one distance from a segment, with different normals: the "
          "lower index decides, in any order", "[surface][normals]") {
  // Segment 0 -> 1 along x; points 4 and 5 both 1/sqrt(2) from it, feet on it, but
  // AB x AQ differs: (0, -1, 1) / sqrt(2) for 4, (0, 1, 1) / sqrt(2) for 5.
  Patch p;
  p.points = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0.25, 0.5, 0.5}, {0.75, 0.5, -0.5}};
  p.on_loop = {1, 1, 1, 1, 0, 0};
  p.loop = {0, 1, 2, 3};
  bool asked = false;
  std::vector<std::vector<Vec3>> seen;
  for (int order : {0, 1, 2}) seen.push_back(normals_of(p, order, asked));
  const Vec3 n0 = seen[0][0];
  CHECK(std::abs(n0.x) < 1e-15);
  CHECK(std::abs(std::abs(n0.y) - std::sqrt(0.5)) < 1e-15);
  CHECK(n0.y * n0.z < 0);  // point 4's normal (up to the loop's sign), not point 5's
  for (const auto& normals : seen)
    for (std::size_t i = 0; i < normals.size(); ++i) {
      CHECK(normals[i].x == seen[0][i].x);
      CHECK(normals[i].y == seen[0][i].y);
      CHECK(normals[i].z == seen[0][i].z);
    }
}
