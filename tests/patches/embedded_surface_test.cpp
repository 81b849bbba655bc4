// Curves embedded in surface patches (issue 15, item 3): Algorithm 3's front
// reaches each embedded segment, takes it as an edge and runs along its other
// side. On curved surfaces (a hemisphere, a cylinder's side), with open chains,
// junctions, closed chains and chains from the boundary, noisy and clean, at
// several sizes: every embedded segment is an edge with a triangle on each side,
// Definition 4 d) holds across every other edge, the Euler count is the patch's,
// nothing is lost; and the same cloud meshed without its curves fails the
// certificate (the test can fail).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <sdmesh/error.h>
#include <sdmesh/mesh.h>
#include <sdmesh/validate.h>

#include "generate/splitmix.h"

using namespace sdmesh;

namespace {

Point3 operator+(const Point3& a, const Point3& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
Point3 operator*(double s, const Point3& a) { return {s * a.x, s * a.y, s * a.z}; }
double dot(const Point3& a, const Point3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
double distance_to_segment(const Point3& q, const Point3& a, const Point3& b) {
  const Point3 ab{b.x - a.x, b.y - a.y, b.z - a.z}, aq{q.x - a.x, q.y - a.y, q.z - a.z};
  const double t = std::clamp(dot(aq, ab) / dot(ab, ab), 0.0, 1.0);
  const Point3 d{aq.x - t * ab.x, aq.y - t * ab.y, aq.z - t * ab.z};
  return std::sqrt(dot(d, d));
}

// A one-patch model under construction: loop curves, embedded chains (closed when
// the first and last point are one), and interior points kept `gap` away from the
// chains.
struct Builder {
  Model m;
  std::vector<std::vector<Point3>> chains;

  // The index of a curve point with exactly these coordinates, added if new.
  std::uint32_t curve_point(const Point3& q) {
    for (std::uint32_t i = 0; i < m.points.size(); ++i)
      if (m.owner[i] == -1 && m.points[i].x == q.x && m.points[i].y == q.y && m.points[i].z == q.z) return i;
    m.points.push_back(q);
    m.owner.push_back(-1);
    return static_cast<std::uint32_t>(m.points.size() - 1);
  }
  // A closed loop through pts (not repeated), run the given way.
  void loop(const std::vector<Point3>& pts) {
    Curve c;
    for (const Point3& q : pts) c.points.push_back(curve_point(q));
    c.points.push_back(c.points.front());
    if (m.patches.empty()) m.patches.emplace_back();
    m.patches[0].loops.push_back(Loop{{CurveRef{static_cast<std::uint32_t>(m.curves.size()), false}}});
    m.curves.push_back(c);
  }
  void chain(const std::vector<Point3>& pts) {
    Curve c;
    for (const Point3& q : pts) c.points.push_back(curve_point(q));
    m.patches[0].embedded.push_back(static_cast<std::uint32_t>(m.curves.size()));
    m.curves.push_back(c);
    chains.push_back(pts);
  }
  // Beside every segment of every chain, a point on each side at `offset` times
  // its length from its midpoint (on the surface: project maps a point onto it,
  // normal gives its normal there). The segment's diametral ball holds both, so no
  // Delaunay-like triangulation has the segment unless it is a constraint.
  template <class Project, class Normal>
  void flank(double offset, Project project, Normal normal) {
    for (const auto& c : chains)
      for (std::size_t k = 0; k + 1 < c.size(); ++k) {
        const Point3 mid = 0.5 * (c[k] + c[k + 1]);
        const Point3 d{c[k + 1].x - c[k].x, c[k + 1].y - c[k].y, c[k + 1].z - c[k].z};
        const Point3 n = normal(mid);
        Point3 side{n.y * d.z - n.z * d.y, n.z * d.x - n.x * d.z, n.x * d.y - n.y * d.x};  // |side| = |d|
        for (double sign : {-1.0, 1.0}) {
          m.points.push_back(project(mid + (sign * offset) * side));
          m.owner.push_back(0);
        }
      }
  }
  void interior(const Point3& q, double gap) {
    for (const auto& c : chains)
      for (std::size_t k = 0; k + 1 < c.size(); ++k)
        if (distance_to_segment(q, c[k], c[k + 1]) < gap) return;
    m.points.push_back(q);
    m.owner.push_back(0);
  }
};

// The unit hemisphere z >= 0, its equator the loop (counter-clockwise seen from
// above: the cap on its left seen from outside), about n points; embedded: a
// meridian arc, a closed circle round the pole, a star of three arcs, and an arc
// from the equator inward. Interior points: a Fibonacci spiral, jittered, each
// moved off the sphere by up to noise * spacing.
Model hemisphere(std::size_t n, double noise, std::uint64_t seed) {
  Builder b;
  const double h = std::sqrt(2 * M_PI / n);  // about the spacing
  auto at = [](double lat, double lon) {
    return Point3{std::cos(lat) * std::cos(lon), std::cos(lat) * std::sin(lon), std::sin(lat)};
  };
  const int n_eq = 4 * std::max(3, static_cast<int>(std::round(2 * M_PI / h / 4)));
  std::vector<Point3> equator;
  for (int k = 0; k < n_eq; ++k) equator.push_back(at(0, 2 * M_PI * k / n_eq));
  b.loop(equator);
  auto arc = [&](double lat0, double lon0, double lat1, double lon1) {
    const int steps = std::max(2, static_cast<int>(std::ceil(std::hypot(lat1 - lat0, lon1 - lon0) / h)));
    std::vector<Point3> pts;
    for (int k = 0; k <= steps; ++k) {
      const double t = static_cast<double>(k) / steps;
      pts.push_back(at(lat0 + t * (lat1 - lat0), lon0 + t * (lon1 - lon0)));
    }
    return pts;
  };
  const double deg = M_PI / 180;
  b.chain(arc(15 * deg, 0.3, 62 * deg, 0.3));  // a crack, both ends inside
  {
    std::vector<Point3> circle;  // closed, round the pole, not a hole
    const int k_max = std::max(6, static_cast<int>(std::ceil(2 * M_PI * std::cos(78 * deg) / h)));
    for (int k = 0; k < k_max; ++k) circle.push_back(at(78 * deg, 2 * M_PI * k / k_max));
    circle.push_back(circle.front());
    b.chain(circle);
  }
  for (double dir : {0.0, 2.1, 4.2})  // a star: three arcs from one point
    b.chain(arc(40 * deg, M_PI, 40 * deg + 18 * deg * std::cos(dir), M_PI + 25 * deg * std::sin(dir)));
  {
    std::vector<Point3> from_loop = arc(0, M_PI / 2, 35 * deg, M_PI / 2);  // from an equator point
    from_loop.front() = equator[static_cast<std::size_t>(n_eq / 4)];
    b.chain(from_loop);
  }
  auto unit = [](const Point3& q) { return (1 / std::sqrt(dot(q, q))) * q; };
  b.flank(0.25, unit, unit);
  detail::SplitMix64 rng(seed);
  const double golden = M_PI * (3 - std::sqrt(5.0));
  for (std::size_t i = 0; i < n; ++i) {
    const double z = 1 - (i + 0.5) / n;  // upper half of the spiral
    if (z < 0.35 * h) continue;          // off the equator
    const double r = std::sqrt(1 - z * z), lon = golden * i + 0.2 * h * rng.symmetric();
    const Point3 q{r * std::cos(lon), r * std::sin(lon), z};
    b.interior((1 + noise * h * rng.symmetric()) * q, 0.45 * h);
  }
  b.m.source.file = "hemisphere";
  return b.m;
}

// The side of a cylinder of radius 1 and height 2 (two loops, the patch on their
// left seen from outside), embedded: a ring round it at mid-height (closed, not a
// hole: it cuts the tube in two), a helix arc, an axial crack, and a crack from the
// top rim down. Interior points on a jittered grid, moved off the surface by up to
// noise * spacing.
Model cylinder(int around, double noise, std::uint64_t seed) {
  Builder b;
  const double h = 2 * M_PI / around;
  const int up = static_cast<int>(std::round(2 / h));
  auto at = [](double theta, double z) { return Point3{std::cos(theta), std::sin(theta), z}; };
  std::vector<Point3> bottom, top;
  for (int k = 0; k < around; ++k) bottom.push_back(at(2 * M_PI * k / around, 0));
  for (int k = around; k > 0; --k) top.push_back(at(2 * M_PI * (k % around) / around, 2));
  b.loop(bottom);
  b.loop(top);
  {
    std::vector<Point3> ring;
    for (int k = 0; k < around; ++k) ring.push_back(at(2 * M_PI * (k + 0.5) / around, 1.0));
    ring.push_back(ring.front());
    b.chain(ring);
  }
  auto path = [&](double t0, double z0, double t1, double z1) {
    const int steps = std::max(2, static_cast<int>(std::ceil(std::hypot(t1 - t0, z1 - z0) / h)));
    std::vector<Point3> pts;
    for (int k = 0; k <= steps; ++k) {
      const double t = static_cast<double>(k) / steps;
      pts.push_back(at(t0 + t * (t1 - t0), z0 + t * (z1 - z0)));
    }
    return pts;
  };
  b.chain(path(0.1, 0.25, 3.0, 0.8));                  // a helix arc
  b.chain(path(4.6, 1.2, 4.6, 1.8));                   // an axial crack
  {
    std::vector<Point3> from_top = path(M_PI, 2, M_PI, 1.45);  // from a top rim point down
    from_top.front() = at(2 * M_PI * (around / 2) / around, 2);
    b.chain(from_top);
  }
  auto radial = [](const Point3& q) { return (1 / std::hypot(q.x, q.y)) * Point3{q.x, q.y, 0}; };
  b.flank(0.25, [&](const Point3& q) { return radial(q) + Point3{0, 0, q.z}; }, radial);
  detail::SplitMix64 rng(seed);
  for (int i = 0; i < around; ++i)
    for (int j = 1; j < up; ++j) {
      const double theta = (i + 0.5 + 0.3 * rng.symmetric()) * h, z = (j + 0.3 * rng.symmetric()) * 2.0 / up;
      const double r = 1 + noise * h * rng.symmetric();
      b.interior({r * std::cos(theta), r * std::sin(theta), z}, 0.45 * h);
    }
  b.m.source.file = "cylinder";
  return b.m;
}

// front_only: the front itself must have closed (no region filled by the recovery
// and no whole-patch projection), as it must on a clean cloud.
void require_constrained(const Model& m, long euler, bool front_only) {
  const MeshResult r = mesh(m);
  if (front_only) CHECK(r.patches[0].n_recovered_regions == 0);
  const ValidationReport v = validate(m, r);
  const std::string first = v.messages.empty() ? "" : v.messages.front();
  CAPTURE(v.n_lost_points, v.n_missing_constraints, v.n_nonmanifold_edges, v.n_open_interior_edges,
          v.n_missing_boundary, v.n_folds, v.n_delaunay_violations, v.euler_characteristic, first);
  CHECK(v.ok());
  CHECK(v.n_missing_constraints == 0);
  CHECK(v.n_delaunay_violations == 0);
  CHECK(v.n_lost_points == 0);
  CHECK(v.euler_characteristic == euler);
  // Every embedded segment an edge run both ways (independent of validate()).
  std::set<std::pair<std::uint32_t, std::uint32_t>> directed;
  for (const auto& t : r.triangles)
    for (int k = 0; k < 3; ++k) directed.insert({t[k], t[(k + 1) % 3]});
  std::size_t missing = 0;
  for (std::uint32_t c : m.patches[0].embedded) {
    const auto& pts = m.curves[c].points;
    for (std::size_t k = 0; k + 1 < pts.size(); ++k)
      missing += !directed.count({pts[k], pts[k + 1]}) || !directed.count({pts[k + 1], pts[k]});
  }
  CHECK(missing == 0);
}

}  // namespace

TEST_CASE("curves embedded in a hemisphere are edges; Definition 4 d) holds across the rest",
          "[embedded][surface]") {
  for (std::size_t n : {300, 2000, 12000})
    for (double noise : {0.0, 0.1, 0.25})
      for (std::uint64_t seed = 1; seed <= 3; ++seed) {
        INFO("n " << n << ", noise " << noise << ", seed " << seed);
        require_constrained(hemisphere(n, noise, seed), 1, noise == 0);
      }
}

TEST_CASE("curves embedded in a cylinder's side, a ring round it among them, are edges",
          "[embedded][surface]") {
  for (int around : {24, 60, 150})
    for (double noise : {0.0, 0.2})
      for (std::uint64_t seed = 1; seed <= 3; ++seed) {
        INFO("around " << around << ", noise " << noise << ", seed " << seed);
        require_constrained(cylinder(around, noise, seed), 0, noise == 0);
      }
}

TEST_CASE("the same surface cloud meshed without its curves fails the certificate", "[embedded][surface][validate]") {
  const Model m = cylinder(60, 0.0, 1);
  Model free = m;
  free.patches[0].embedded.clear();
  const ValidationReport v = validate(m, mesh(free));
  CHECK(v.n_missing_constraints > 0);
  CHECK(!v.ok());
}

TEST_CASE("crossing curves embedded in a surface patch are an InputError naming both", "[embedded][surface][bad]") {
  // An arc along the parallel at 40 degrees across the crack at longitude 0.3, with
  // no shared point: no mesh can have both as edges.
  Builder b;
  b.m = hemisphere(2000, 0.0, 1);
  auto at = [](double lat, double lon) {
    return Point3{std::cos(lat) * std::cos(lon), std::cos(lat) * std::sin(lon), std::sin(lat)};
  };
  std::vector<Point3> across;
  for (int k = 0; k <= 6; ++k) across.push_back(at(40 * M_PI / 180, 0.05 + 0.08 * k));
  b.chain(across);
  std::string what;
  try {
    mesh(b.m);
  } catch (const InputError& e) {
    what = e.what();
  }
  CAPTURE(what);
  CHECK(what.find("hemisphere") != std::string::npos);
  CHECK(what.find("embedded segment") != std::string::npos);
  CHECK(what.find("intersects embedded segment") != std::string::npos);
  // The same arc moved off the crack (longitudes 0.45 to 0.93) is accepted.
  Builder apart;
  apart.m = hemisphere(2000, 0.0, 1);
  std::vector<Point3> beside;
  for (int k = 0; k <= 6; ++k) beside.push_back(at(40 * M_PI / 180, 0.45 + 0.08 * k));
  apart.chain(beside);
  CHECK(validate(apart.m, mesh(apart.m)).n_missing_constraints == 0);
}
