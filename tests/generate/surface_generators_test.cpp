// The surface generators of the paper's section 6 (generate/surface_generators.cpp):
// models pass check_model, seams are
// shared and used once each way, points lie on the analytic surface and are well
// spread, loops run counter-clockwise seen from the outward normal.
#include <dirent.h>
#include <sdmesh/error.h>
#include <sdmesh/generate.h>
#include <sdmesh/io.h>
#include <sdmesh/mesh.h>
#include <sdmesh/model.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <set>
#include <sstream>
#include <string>
#include <tuple>
#include <unordered_map>
#include <vector>

using namespace sdmesh;

namespace {

constexpr double kPi = 3.14159265358979323846;

using Vec = std::array<double, 3>;

Vec vec(const Point3& p) { return {p.x, p.y, p.z}; }
double dot(const Vec& a, const Vec& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Vec cross(const Vec& a, const Vec& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double norm(const Vec& a) { return std::sqrt(dot(a, a)); }

/// What a test knows about one generated surface.
struct Surface {
  std::function<Model(double)> make;
  std::vector<double> rhos;
  /// |F(p)|, F = 0 on the surface (the smallest over the surface's pieces).
  std::function<double(const Point3&)> residual;
  /// The outward unit normal at point p of patch `patch`.
  std::function<Vec(std::size_t patch, const Point3&)> normal;
  /// The patch whose interior should hold p (an interior point of the model).
  std::function<int(const Point3&)> patch_of;
  /// True for points on the free boundary (curves used once); none if closed.
  std::function<bool(const Point3&)> on_free_boundary;
  int euler;  ///< Euler characteristic of the surface
};

double angle(double y, double x) {
  const double a = std::atan2(y, x);
  return a < 0 ? a + 2 * kPi : a;
}

/// Index of the sector of width 2*pi/k holding angle a (in [0, 2*pi)).
int sector(double a, int k) { return std::min(k - 1, static_cast<int>(a / (2 * kPi / k))); }

Surface torus() {
  Surface s;
  s.make = generate_torus;
  s.rhos = {0.35, 0.1, 1.0};
  s.residual = [](const Point3& p) {
    const double d = std::hypot(p.x, p.y) - 2;
    return std::abs(d * d + p.z * p.z - 1);
  };
  s.normal = [](std::size_t, const Point3& p) {
    const double h = std::hypot(p.x, p.y);
    const Vec n = {p.x - 2 * p.x / h, p.y - 2 * p.y / h, p.z};
    return Vec{n[0] / norm(n), n[1] / norm(n), n[2] / norm(n)};
  };
  s.patch_of = [](const Point3& p) {
    const double phi = angle(p.z, std::hypot(p.x, p.y) - 2);
    return sector(angle(p.y, p.x), 4) + 4 * sector(phi, 2);
  };
  s.on_free_boundary = [](const Point3&) { return false; };
  s.euler = 0;
  return s;
}

Surface cylinder_sphere() {
  Surface s;
  s.make = generate_cylinder_sphere;
  s.rhos = {0.09, 0.03, 0.5};
  s.residual = [](const Point3& p) {
    const double r2 = p.x * p.x + p.y * p.y;
    if (p.z <= 2 && p.z >= 0) return std::abs(r2 - 1);
    if (p.z > 2) return std::abs(r2 + (p.z - 1.25) * (p.z - 1.25) - 1.5625);
    return 1.0;
  };
  s.normal = [](std::size_t patch, const Point3& p) {
    const Vec n = patch < 3 ? Vec{p.x, p.y, 0} : Vec{p.x, p.y, p.z - 1.25};
    return Vec{n[0] / norm(n), n[1] / norm(n), n[2] / norm(n)};
  };
  s.patch_of = [](const Point3& p) { return p.z > 2 ? 3 : sector(angle(p.y, p.x), 3); };
  s.on_free_boundary = [](const Point3& p) { return p.z == 0; };
  s.euler = 1;
  return s;
}

Surface cylinder_cuboid() {
  Surface s;
  s.make = generate_cylinder_cuboid;
  s.rhos = {0.15, 0.05, 0.25};
  s.residual = [](const Point3& p) {
    const double r2 = p.x * p.x + p.y * p.y;
    double best = 1;
    // The box: inside its bounds and on one of its planes; the top face outside the hole.
    if (std::abs(p.x) <= 1.25 && std::abs(p.y) <= 1 && p.z >= -1 && p.z <= 0) {
      best = std::min(
          {best, std::abs(std::abs(p.x) - 1.25), std::abs(std::abs(p.y) - 1), std::abs(p.z + 1)});
      if (r2 >= 0.25 - 1e-12) best = std::min(best, std::abs(p.z));
    }
    if (p.z >= 0 && p.z <= 1) best = std::min(best, std::abs(r2 - 0.25));  // the cylinder
    if (r2 <= 0.25 + 1e-12) best = std::min(best, std::abs(p.z - 1));      // the lid
    return best;
  };
  s.normal = [](std::size_t patch, const Point3& p) {
    static const std::array<Vec, 6> faces = {
        {{0, 0, 1}, {0, 0, -1}, {0, -1, 0}, {0, 1, 0}, {-1, 0, 0}, {1, 0, 0}}};
    if (patch < 6) return faces[patch];
    if (patch == 9) return Vec{0, 0, 1};
    return Vec{2 * p.x, 2 * p.y, 0};
  };
  s.patch_of = [](const Point3& p) {
    if (p.z == 0) return 0;
    if (p.z == -1) return 1;
    if (p.y == -1) return 2;
    if (p.y == 1) return 3;
    if (p.x == -1.25) return 4;
    if (p.x == 1.25) return 5;
    if (p.z == 1) return 9;
    return 6 + sector(angle(p.y, p.x), 3);
  };
  s.on_free_boundary = [](const Point3&) { return false; };
  s.euler = 2;
  return s;
}

Surface sphere_cap() {
  Surface s;
  s.make = generate_sphere_cap;
  s.rhos = {sphere_cap_rho_for_triangles(kSphereCapTriangles), 0.1, 0.5};
  s.residual = [](const Point3& p) { return std::abs(p.x * p.x + p.y * p.y + p.z * p.z - 1); };
  s.normal = [](std::size_t, const Point3& p) { return vec(p); };
  s.patch_of = [](const Point3& p) { return sector(angle(p.y, p.x), 3); };
  s.on_free_boundary = [](const Point3& p) { return std::abs(p.z - 0.5) < 1e-12; };
  s.euler = 1;
  return s;
}

/// How often each curve is used by the loops.
std::vector<int> curve_uses(const Model& m) {
  std::vector<int> uses(m.curves.size(), 0);
  for (const Patch& p : m.patches)
    for (const Loop& l : p.loops)
      for (const CurveRef& r : l.curves) ++uses[r.curve];
  return uses;
}

/// The points on curves used once, without repeats.
std::set<std::uint32_t> free_boundary_points(const Model& m) {
  const std::vector<int> uses = curve_uses(m);
  std::set<std::uint32_t> pts;
  for (std::size_t c = 0; c < m.curves.size(); ++c)
    if (uses[c] == 1) pts.insert(m.curves[c].points.begin(), m.curves[c].points.end());
  return pts;
}

/// The smallest distance between two points, by a bucket grid of cell h (so only
/// distances below h are found; returns h when none is).
double min_distance(const Model& m, double h) {
  std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> cells;
  const auto cell = [h](double v) { return static_cast<std::int64_t>(std::floor(v / h)); };
  const auto key = [](std::int64_t i, std::int64_t j, std::int64_t k) {
    return (static_cast<std::uint64_t>(i + (1 << 20)) << 42) ^
           (static_cast<std::uint64_t>(j + (1 << 20)) << 21) ^
           static_cast<std::uint64_t>(k + (1 << 20));
  };
  for (std::uint32_t i = 0; i < m.points.size(); ++i) {
    const Point3& p = m.points[i];
    cells[key(cell(p.x), cell(p.y), cell(p.z))].push_back(i);
  }
  double best = h;
  for (std::uint32_t i = 0; i < m.points.size(); ++i) {
    const Point3& p = m.points[i];
    for (std::int64_t dx = -1; dx <= 1; ++dx)
      for (std::int64_t dy = -1; dy <= 1; ++dy)
        for (std::int64_t dz = -1; dz <= 1; ++dz) {
          const auto it = cells.find(key(cell(p.x) + dx, cell(p.y) + dy, cell(p.z) + dz));
          if (it == cells.end()) continue;
          for (const std::uint32_t j : it->second) {
            if (j <= i) continue;
            const Point3& q = m.points[j];
            best = std::min(best, std::sqrt((p.x - q.x) * (p.x - q.x) + (p.y - q.y) * (p.y - q.y) +
                                            (p.z - q.z) * (p.z - q.z)));
          }
        }
  }
  return best;
}

std::size_t distinct_coordinates(const Model& m) {
  std::vector<std::tuple<double, double, double>> c;
  c.reserve(m.points.size());
  for (const Point3& p : m.points) c.emplace_back(p.x, p.y, p.z);
  std::sort(c.begin(), c.end());
  return static_cast<std::size_t>(std::unique(c.begin(), c.end()) - c.begin());
}

/// V - E + sum over patches of (2 - loops): the Euler characteristic of the
/// surface, when every curve is an open arc meeting others only at its ends, and
/// every patch is a disk with holes.
long patch_complex_euler(const Model& m) {
  std::set<std::uint32_t> ends;
  for (const Curve& c : m.curves) {
    ends.insert(c.points.front());
    ends.insert(c.points.back());
  }
  long faces = 0;
  for (const Patch& p : m.patches) faces += 2 - static_cast<long>(p.loops.size());
  return static_cast<long>(ends.size()) - static_cast<long>(m.curves.size()) + faces;
}

void check_surface(const Surface& s, const char* name) {
  for (const double rho : s.rhos) {
    CAPTURE(name, rho);
    const Model m = s.make(rho);
    REQUIRE_NOTHROW(check_model(m));
    REQUIRE(m.points.size() > 20);

    // Tags 1..P; interior points owned by the patch whose region holds them.
    for (std::size_t p = 0; p < m.patches.size(); ++p)
      CHECK(m.patches[p].tag == static_cast<int>(p) + 1);
    std::size_t wrong_owner = 0, off_surface = 0;
    double worst = 0;
    for (std::size_t i = 0; i < m.points.size(); ++i) {
      const double r = s.residual(m.points[i]);
      worst = std::max(worst, r);
      off_surface += !(r < 1e-12);
      if (m.owner[i] >= 0) wrong_owner += m.owner[i] != s.patch_of(m.points[i]);
    }
    CAPTURE(worst);
    CHECK(off_surface == 0);
    CHECK(wrong_owner == 0);

    // Seams are used once each way (check_model checked the direction); the free
    // boundary is exactly the expected one.
    const std::vector<int> uses = curve_uses(m);
    const std::set<std::uint32_t> free = free_boundary_points(m);
    std::size_t expected_free = 0;
    for (const Point3& p : m.points) expected_free += s.on_free_boundary(p);
    CHECK(free.size() == expected_free);
    for (const std::uint32_t v : free) CHECK(s.on_free_boundary(m.points[v]));
    if (expected_free == 0)
      CHECK(std::count(uses.begin(), uses.end(), 2) == static_cast<long>(uses.size()));
    CHECK(patch_complex_euler(m) == s.euler);

    // Shared seam points are one index each; the points are well spread.
    CHECK(distinct_coordinates(m) == m.points.size());
    CHECK(min_distance(m, 0.5 * rho) >= 0.3 * rho);

    // Loops run counter-clockwise seen from the outward normal: the loops' vector
    // area (half the sum of p_i x p_(i+1)) points along the patch's mean normal.
    const std::vector<std::vector<std::uint32_t>> interior = interior_points(m);
    for (std::size_t p = 0; p < m.patches.size(); ++p) {
      CAPTURE(p);
      const std::vector<std::vector<std::uint32_t>> loops = patch_loops(m, p);
      Vec area{0, 0, 0}, mean{0, 0, 0};
      for (const auto& loop : loops)
        for (std::size_t k = 0; k < loop.size(); ++k) {
          const Vec c = cross(vec(m.points[loop[k]]), vec(m.points[loop[(k + 1) % loop.size()]]));
          for (int a = 0; a < 3; ++a) area[a] += 0.5 * c[a];
        }
      std::vector<std::uint32_t> samples = interior[p];
      if (samples.empty()) samples = loops[0];
      for (const std::uint32_t v : samples) {
        const Vec n = s.normal(p, m.points[v]);
        for (int a = 0; a < 3; ++a) mean[a] += n[a];
      }
      CHECK(dot(area, mean) > 0.9 * norm(area) * norm(mean));
    }
  }
}

/// Bad rho values throw InputError: not positive, not finite, above the largest
/// rho, or so small that the model would have more than 2e7 points (area / rho^2
/// is a little below the exact count, so area / 2.05e7 is just too small).
void check_bad_rho(const std::function<Model(double)>& make, double too_large, double area) {
  for (const double rho :
       {0.0, -0.1, std::nan(""), HUGE_VAL, too_large, 1e-5, 1e-300, std::sqrt(area / 2.05e7)}) {
    CAPTURE(rho);
    CHECK_THROWS_AS(make(rho), InputError);
  }
}

}  // namespace

TEST_CASE("torus: 8 patches, closed, every curve a seam", "[patches][generate][surface]") {
  check_surface(torus(), "torus");
  const Model m = generate_torus(0.35);
  CHECK(m.patches.size() == 8);
  CHECK(m.curves.size() == 16);
  for (const Patch& p : m.patches) CHECK(p.loops.size() == 1);
  check_bad_rho(generate_torus, 1.01, 4 * kPi * kPi * 2);
}

TEST_CASE("cylinder joined to a spherical cap: bottom circle free",
          "[patches][generate][surface]") {
  check_surface(cylinder_sphere(), "cylinder-sphere");
  const Model m = generate_cylinder_sphere(0.09);
  CHECK(m.patches.size() == 4);
  const std::vector<int> uses = curve_uses(m);
  CHECK(std::count(uses.begin(), uses.end(), 1) == 3);
  check_bad_rho(generate_cylinder_sphere, 0.51, 16.5);
}

TEST_CASE("cylinder standing on a cuboid: a closed solid", "[patches][generate][surface]") {
  check_surface(cylinder_cuboid(), "cylinder-cuboid");
  const Model m = generate_cylinder_cuboid(0.15);
  REQUIRE(m.patches.size() == 10);
  CHECK(m.patches[0].loops.size() == 2);  // the top face has the cylinder's hole
  check_bad_rho(generate_cylinder_cuboid, 0.26, 22);
}

TEST_CASE("sphere cap: 3 sectors meeting at the pole, rim free", "[patches][generate][surface]") {
  check_surface(sphere_cap(), "sphere-cap");
  const Model m = generate_sphere_cap(0.1);
  REQUIRE(m.patches.size() == 3);
  // The pole is one curve point, the first point of all three seams.
  CHECK(m.points[0].z == 1);
  CHECK(m.owner[0] == -1);
  for (std::size_t s = 0; s < 3; ++s) CHECK(m.curves[s].points.front() == 0);
  check_bad_rho(generate_sphere_cap, 0.6, kPi);
}

TEST_CASE("sphere_cap_rho_for_triangles hits the paper's Table 1 sizes",
          "[patches][generate][surface]") {
  for (const double target : {326.0, 530.0, 1286.0, 4963.0, 7779.0, 10279.0, 1e5}) {
    CAPTURE(target);
    const double rho = sphere_cap_rho_for_triangles(target);
    const Model m = generate_sphere_cap(rho);
    const double b = static_cast<double>(free_boundary_points(m).size());
    const double triangles = 2.0 * static_cast<double>(m.points.size()) - b - 2;
    CAPTURE(rho, triangles);
    CHECK(std::abs(triangles - target) <= 0.05 * target);
  }
  for (const double bad : {0.0, 10.0, -5.0, 5e7, std::nan(""), HUGE_VAL}) {
    CAPTURE(bad);
    CHECK_THROWS_AS(sphere_cap_rho_for_triangles(bad), InputError);
  }
}

TEST_CASE("surface generators at 1e7 points", "[patches][generate][surface][slow]") {
  // About 1e7 points each: 2e7 triangles for the cap; the size limit holds.
  {
    const Model cap = generate_sphere_cap(sphere_cap_rho_for_triangles(2e7));
    const double b = static_cast<double>(free_boundary_points(cap).size());
    CHECK(std::abs(2.0 * static_cast<double>(cap.points.size()) - b - 2 - 2e7) <= 0.05 * 2e7);
    CHECK_NOTHROW(check_model(cap));
  }
  const Model torus = generate_torus(std::sqrt(4 * kPi * kPi * 2 / 1e7));
  CHECK(torus.points.size() > 9000000);
  CHECK(torus.points.size() < 11000000);
  CHECK_NOTHROW(check_model(torus));
}
