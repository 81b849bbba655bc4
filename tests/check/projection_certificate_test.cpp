// validate()'s projection proof that a mesh meets itself nowhere
// (check/projection_certificate.h): the free-curve test on hand-made curves, and
// on meshes broken in ways that keep some of the proof's conditions (a second
// sheet over the first, tilted through it or shifted off it; folded vertices;
// holes; reversed triangles), validate()'s intersection count against the grid's
// (itself checked against all pairs in validate_test.cpp). Wherever the proof
// holds the grid must find nothing; and the sweep must meet both outcomes.
#include <sdmesh/generate.h>
#include <sdmesh/mesh.h>
#include <sdmesh/model.h>
#include <sdmesh/validate.h>

#include <algorithm>
#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "check/projection_certificate.h"
#include "check/self_intersection.h"
#include "test_models.h"

using namespace sdmesh;
using detail::AxisProjection;
using detail::Vec3;
using Edge = std::array<std::uint32_t, 2>;
using Tri = std::array<std::uint32_t, 3>;

namespace {

// Closed polygons through the points given, as directed free edges (points
// numbered in the order the polygons list them).
struct Curves {
  std::vector<Vec3> points;
  std::vector<Edge> edges;
  void add(const std::vector<std::array<double, 2>>& polygon) {
    const auto first = static_cast<std::uint32_t>(points.size());
    for (const auto& p : polygon) points.push_back({p[0], p[1], 0});
    const auto n = static_cast<std::uint32_t>(polygon.size());
    for (std::uint32_t i = 0; i < n; ++i) edges.push_back({first + i, first + (i + 1) % n});
  }
  bool bound_once() const { return detail::free_curves_bound_once(edges, points.data(), AxisProjection{0, 1}); }
};

std::vector<std::array<double, 2>> square(double x0, double y0, double side, bool ccw) {
  std::vector<std::array<double, 2>> s = {{x0, y0}, {x0 + side, y0}, {x0 + side, y0 + side}, {x0, y0 + side}};
  if (!ccw) std::reverse(s.begin(), s.end());
  return s;
}

}  // namespace

TEST_CASE("projection proof: free curves simple, disjoint, wound 0 or 1 times", "[validate][projection]") {
  auto one = [](std::vector<std::vector<std::array<double, 2>>> polys) {
    Curves c;
    for (const auto& p : polys) c.add(p);
    return c.bound_once();
  };
  CHECK(one({square(0, 0, 1, true)}));
  CHECK_FALSE(one({square(0, 0, 1, false)}));  // clockwise alone: wound -1 inside
  CHECK(one({square(0, 0, 4, true), square(1, 1, 1, false)}));         // a hole
  CHECK_FALSE(one({square(0, 0, 4, true), square(1, 1, 1, true)}));    // a second layer: wound twice
  CHECK(one({square(0, 0, 1, true), square(2, 0, 1, true)}));          // side by side
  CHECK_FALSE(one({square(0, 0, 2, true), square(1, 1, 2, true)}));    // overlapping, crossing edges
  CHECK(one({square(0, 0, 8, true), square(1, 1, 6, false), square(2, 2, 4, true), square(3, 3, 2, false)}));
  CHECK_FALSE(one({square(0, 0, 8, true), square(1, 1, 6, false), square(2, 2, 4, false)}));  // wound -1
  CHECK_FALSE(one({square(0, 0, 2, true), square(2, 0, 2, true)}));    // sharing a side
  CHECK_FALSE(one({square(0, 0, 2, true), {{2, 1}, {3, 0}, {3, 2}}}));  // a corner on another's side
  CHECK_FALSE(one({{{0, 0}, {2, 0}, {2, 2}, {0, 2}, {2, 1}, {-1, 1}}}));  // crossing itself
  CHECK_FALSE(one({{{0, 0}, {2, 0}, {1, 0}, {1, 1}}}));  // folding back along itself at (2, 0)
  CHECK_FALSE(one({{{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0, 0.5}, {0, 0.25}, {0, 0.75}}}));  // back along a side

  // A vertex on two curves (pinched), and a chain that does not close.
  Curves pinched;
  pinched.add(square(0, 0, 1, true));
  pinched.points.push_back({2, 0, 0});
  pinched.points.push_back({2, 1, 0});
  pinched.edges.push_back({2, 4});
  pinched.edges.push_back({4, 5});
  pinched.edges.push_back({5, 2});
  CHECK_FALSE(pinched.bound_once());
  Curves open;
  open.add(square(0, 0, 1, true));
  open.edges.pop_back();
  CHECK_FALSE(open.bound_once());
  // No free edges at all: nothing to wind (a mesh with every triangle turning one
  // way and no free edge has no triangles).
  CHECK(Curves{}.bound_once());

  // A curve exactly through a vertex's height (the half-open crossing rule) and
  // a hole whose lowest point is level with the outer curve's corner.
  CHECK(one({{{0, 0}, {4, 0}, {4, 4}, {0, 4}}, {{1, 0.5}, {1, 2}, {2, 1}, {3, 2}, {3, 0.5}}}));
  CHECK(one({{{0, 0}, {4, -1}, {4, 4}, {0, 4}}, {{1, 1}, {2, 2}, {2, 1}}}));
}

namespace {

// The proof's conditions, as validate() takes them: every triangle turns one way
// in the dominant axis plane, every edge has one triangle or two running it
// opposite ways, and the free curves bound once.
bool proof_holds(const std::vector<Vec3>& P, const std::vector<Tri>& tris) {
  AxisProjection proj = detail::dominant_projection(P.data(), tris);
  std::size_t ccw = 0, cw = 0;
  for (const Tri& t : tris) {
    const int s = detail::orient2d(proj(P[t[0]]), proj(P[t[1]]), proj(P[t[2]]));
    ccw += s > 0;
    cw += s < 0;
  }
  if (tris.empty() || (ccw != tris.size() && cw != tris.size())) return false;
  if (cw == tris.size()) proj = proj.mirrored();
  std::map<Edge, int> directed;
  for (const Tri& t : tris)
    for (int k = 0; k < 3; ++k) ++directed[{t[k], t[(k + 1) % 3]}];
  std::vector<Edge> free;
  for (const auto& [e, n] : directed) {
    const auto back = directed.find({e[1], e[0]});
    const int m = back == directed.end() ? 0 : back->second;
    if (n > 1 || m > 1) return false;
    if (m == 0) free.push_back(e);
  }
  return detail::free_curves_bound_once(free, P.data(), proj);
}

struct Case {
  std::string name;
  Model model;
};

// A copy of the connected region of up to `size` triangles around triangle `seed`
// (breadth first over shared edges), on new points moved by (dx, dy) and
// lifted to z + dz + tilt * (x - x_seed): a second sheet over the first.
void add_sheet(Model& m, MeshResult& r, std::uint32_t seed, std::size_t size, double dx, double dy, double dz,
               double tilt, bool reversed) {
  std::map<Edge, std::vector<std::uint32_t>> by_edge;
  for (std::uint32_t t = 0; t < r.triangles.size(); ++t)
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t a = r.triangles[t][k], b = r.triangles[t][(k + 1) % 3];
      by_edge[{std::min(a, b), std::max(a, b)}].push_back(t);
    }
  std::vector<std::uint32_t> region = {seed};
  std::vector<char> taken(r.triangles.size(), 0);
  taken[seed] = 1;
  for (std::size_t i = 0; i < region.size() && region.size() < size; ++i) {
    const Tri t = r.triangles[region[i]];
    for (int k = 0; k < 3 && region.size() < size; ++k) {
      const std::uint32_t a = t[k], b = t[(k + 1) % 3];
      for (std::uint32_t u : by_edge[{std::min(a, b), std::max(a, b)}])
        if (!taken[u] && region.size() < size) {
          taken[u] = 1;
          region.push_back(u);
        }
    }
  }
  const double x_seed = m.points[r.triangles[seed][0]].x;
  std::map<std::uint32_t, std::uint32_t> copy;
  for (std::uint32_t t : region) {
    Tri c;
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t v = r.triangles[t][k];
      auto it = copy.find(v);
      if (it == copy.end()) {
        const Point3 p = m.points[v];
        it = copy.emplace(v, static_cast<std::uint32_t>(m.points.size())).first;
        m.points.push_back({p.x + dx, p.y + dy, p.z + dz + tilt * (p.x - x_seed)});
        m.owner.push_back(0);
      }
      c[k] = it->second;
    }
    if (reversed) std::swap(c[1], c[2]);
    r.triangles.push_back(c);
    r.triangle_patch.push_back(r.triangle_patch[t]);
  }
}

}  // namespace

TEST_CASE("projection proof: validate() counts the intersections the grid counts, on broken meshes",
          "[validate][projection]") {
  std::vector<Case> bases;
  bases.push_back({"sphere cap", generate_sphere_cap(sphere_cap_rho_for_triangles(3000))});
  bases.push_back({"plane holes", generate_plane_holes(0.04, 5)});
  bases.push_back({"cylinder-sphere", generate_cylinder_sphere(0.2)});  // no axis plane holds it
  std::size_t proved = 0, refused = 0, with_crossings = 0, refused_without = 0;
  for (const Case& base : bases) {
    Options o;
    o.stitch = false;
    const MeshResult clean = mesh(base.model, o);
    REQUIRE(validate(base.model, clean).ok());
    double h = 0;  // mean edge length
    for (const Tri& t : clean.triangles) {
      const Point3 &a = base.model.points[t[0]], &b = base.model.points[t[1]];
      h += std::hypot(a.x - b.x, a.y - b.y, a.z - b.z);
    }
    h /= static_cast<double>(clean.triangles.size());
    test::Rng rng(7);
    for (int trial = 0; trial < 48; ++trial) {
      Model m = base.model;
      MeshResult r = clean;
      const int kind = trial % 6;
      const auto n_tris = static_cast<std::uint32_t>(r.triangles.size());
      const auto pick = [&rng](std::uint32_t n) { return static_cast<std::uint32_t>(rng.uniform() * n) % n; };
      const bool plane = is_plane(base.model);
      if (kind == 0) {
        // Vertices moved by up to 3 spacings (in the plane for a plane model).
        const double s = h * (trial % 4 == 0 ? 0.4 : 3.0);
        for (int k = 0; k < 3; ++k) {
          Point3& p = m.points[r.triangles[pick(n_tris)][0]];
          p.x += rng.uniform(-s, s);
          p.y += rng.uniform(-s, s);
          if (!plane) p.z += rng.uniform(-s, s);
        }
      } else if (kind == 1) {
        // A sheet tilted through the surface (crossing it).
        add_sheet(m, r, pick(n_tris), 10 + pick(40), 0, 0, 0.2 * h, 0.5, false);
      } else if (kind == 2) {
        // A sheet above the surface, apart from it, shifted in the plane (over the
        // rim at times): wound twice where it lies over the surface.
        add_sheet(m, r, pick(n_tris), 10 + pick(40), rng.uniform(-3, 3) * h, rng.uniform(-3, 3) * h,
                  plane ? 1e-3 : 2 * h, 0, trial % 4 == 2);
      } else if (kind == 3) {
        // Holes: triangles taken out (the proof must accept their clockwise curves).
        for (int k = 0; k < 4; ++k) {
          const std::uint32_t t = pick(static_cast<std::uint32_t>(r.triangles.size()));
          r.triangles.erase(r.triangles.begin() + t);
          r.triangle_patch.erase(r.triangle_patch.begin() + t);
        }
      } else if (kind == 4) {
        // One triangle reversed, or one moved onto another's place.
        const std::uint32_t t = pick(n_tris);
        if (trial % 4 == 0) std::swap(r.triangles[t][1], r.triangles[t][2]);
        else r.triangles[t] = r.triangles[pick(n_tris)];
      } else {
        // A rim vertex pushed in or out by up to 2 spacings.
        std::uint32_t v = 0;
        for (int tries = 0; tries < 1000; ++tries) {
          v = r.triangles[pick(n_tris)][pick(3)];
          if (m.owner[v] < 0) break;
        }
        const double s = 2 * h;
        m.points[v].x += rng.uniform(-s, s);
        m.points[v].y += rng.uniform(-s, s);
      }
      std::vector<Vec3> P;
      for (const Point3& p : m.points) P.push_back({p.x, p.y, p.z});
      const bool planar = is_plane(m);
      const auto expected = detail::find_self_intersections(P, r.triangles, planar).n_pairs;
      const ValidationReport v = validate(m, r);
      const bool holds = proof_holds(P, r.triangles);
      CAPTURE(base.name, trial, kind, expected, holds);
      CHECK(v.n_intersections == expected);
      if (holds) {
        CHECK(expected == 0);
        ++proved;
      } else {
        ++refused;
        if (expected == 0) ++refused_without;
      }
      if (expected > 0) ++with_crossings;
    }
  }
  // Both ways through validate(), and broken meshes that do cross.
  CAPTURE(proved, refused, with_crossings, refused_without);
  CHECK(proved >= 20);
  CHECK(refused >= 40);
  CHECK(with_crossings >= 20);
  CHECK(refused_without >= 5);
}

TEST_CASE("projection proof: the meshes of the generators are proved, or tested pair by pair",
          "[validate][projection]") {
  // Height fields (the cap, the plane) are proved; closed or wrapped surfaces are
  // not, and validate() still finds them clean.
  struct Want {
    Model model;
    bool proved;
  };
  std::vector<Want> wants;
  wants.push_back({generate_sphere_cap(sphere_cap_rho_for_triangles(20000)), true});
  wants.push_back({generate_plane_holes(0.02, 3), true});
  wants.push_back({generate_square_lattice(40, 0.5), true});
  wants.push_back({generate_torus(0.3), false});
  wants.push_back({generate_cylinder_cuboid(0.15), false});
  for (const Want& w : wants) {
    Options o;
    o.stitch = false;
    const MeshResult r = mesh(w.model, o);
    std::vector<Vec3> P;
    for (const Point3& p : w.model.points) P.push_back({p.x, p.y, p.z});
    CHECK(proof_holds(P, r.triangles) == w.proved);
    const ValidationReport v = validate(w.model, r);
    CHECK(v.ok());
    CHECK(v.n_intersections == 0);
  }
}

namespace {

// The free-curve test by brute force: every pair of edges (exact), the winding
// numbers by summed angles (the random polygons keep their vertices well apart
// from the other curves, so the sum rounds to the right integer).
bool bound_once_by_brute_force(const Curves& c, const std::vector<std::vector<std::uint32_t>>& polygons) {
  const auto& P = c.points;
  auto at = [&P](std::uint32_t v) { return detail::Vec2{P[v].x, P[v].y}; };
  const std::size_t n = c.edges.size();
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      const Edge &e = c.edges[i], &f = c.edges[j];
      if (e[1] == f[0] || f[1] == e[0]) {
        // Following each other: they must not run back along each other.
        const bool ef = e[1] == f[0];
        const detail::Vec2 shared = at(ef ? e[1] : e[0]), u = at(ef ? e[0] : e[1]), w = at(ef ? f[1] : f[0]);
        if (detail::orient2d(u, shared, w) == 0 && detail::dot_sign(shared, u, shared, w) > 0) return false;
        if (e[1] == f[0] && f[1] == e[0]) return false;
        continue;
      }
      if (detail::segments_meet(at(e[0]), at(e[1]), at(f[0]), at(f[1]))) return false;
    }
  for (std::size_t k = 0; k < polygons.size(); ++k) {
    const auto& poly = polygons[k];
    long double area = 0;
    for (std::size_t i = 0; i < poly.size(); ++i) {
      const auto &a = P[poly[i]], &b = P[poly[(i + 1) % poly.size()]];
      area += static_cast<long double>(a.x) * b.y - static_cast<long double>(b.x) * a.y;
    }
    const auto& q = P[poly[0]];
    double turn = 0;
    for (std::size_t m = 0; m < polygons.size(); ++m) {
      if (m == k) continue;
      const auto& other = polygons[m];
      for (std::size_t i = 0; i < other.size(); ++i) {
        const auto &a = P[other[i]], &b = P[other[(i + 1) % other.size()]];
        double d = std::atan2(b.y - q.y, b.x - q.x) - std::atan2(a.y - q.y, a.x - q.x);
        while (d > M_PI) d -= 2 * M_PI;
        while (d < -M_PI) d += 2 * M_PI;
        turn += d;
      }
    }
    const long winding = std::lround(turn / (2 * M_PI));
    if (winding != (area > 0 ? 0 : 1)) return false;
  }
  return true;
}

}  // namespace

TEST_CASE("projection proof: free curves, the grid against all pairs on random polygons", "[validate][projection]") {
  // One to four star polygons either way round, placed at random, nested at times
  // (a hole in the first, an island in the hole); half the cases on a coarse
  // lattice (shared points, touching and collinear edges).
  test::Rng rng(2026);
  std::size_t accepted = 0, refused = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const bool snap = trial % 2 == 1;
    const int k = 1 + static_cast<int>(rng.uniform() * 4);
    std::vector<std::vector<test::XY>> polys;
    for (int i = 0; i < k; ++i) {
      const bool nest = i > 0 && rng.uniform() < 0.4;
      const double cx = nest ? 5 : rng.uniform(0, 10), cy = nest ? 5 : rng.uniform(0, 10);
      const double r0 = nest ? 3.0 / (i + 1) : rng.uniform(0.5, 3), r1 = r0 * rng.uniform(1, nest ? 1.3 : 2);
      const int n = 3 + static_cast<int>(rng.uniform() * 28);
      polys.push_back(test::star_polygon(rng, cx, cy, r0, r1, n, rng.uniform() < (nest ? 0.7 : 0.3)));
    }
    if (trial % 7 == 0) polys[0] = test::star_polygon(rng, 5, 5, 4, 4.5, 24, false);
    Curves c;
    std::vector<std::vector<std::uint32_t>> index;
    for (auto& poly : polys) {
      std::vector<std::array<double, 2>> pts;
      for (const auto& p : poly) {
        std::array<double, 2> q = {p.x, p.y};
        if (snap) q = {std::round(p.x * 2) / 2, std::round(p.y * 2) / 2};
        if (!pts.empty() && pts.back() == q) continue;
        pts.push_back(q);
      }
      while (pts.size() > 1 && pts.back() == pts.front()) pts.pop_back();
      if (pts.size() < 3) continue;
      std::vector<std::uint32_t> ids;
      for (std::size_t j = 0; j < pts.size(); ++j) ids.push_back(static_cast<std::uint32_t>(c.points.size() + j));
      c.add(pts);
      index.push_back(ids);
    }
    if (index.empty()) continue;
    CAPTURE(trial);
    const bool expected = bound_once_by_brute_force(c, index);
    CHECK(c.bound_once() == expected);
    (expected ? accepted : refused) += 1;
  }
  CAPTURE(accepted, refused);
  CHECK(accepted > 300);
  CHECK(refused > 300);
}
