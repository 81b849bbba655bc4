// The certificate of validate() (issue 11, item 4): correct meshes of the
// generators and CAD files pass every check; each check fails, with the exact
// count, on a correct mesh broken on purpose (on planes and on surfaces): a
// flipped edge, a duplicated triangle, a vertex with two fans, a triangle crossing
// the surface, a triangle in the wrong patch, a patch with the wrong Euler
// characteristic. The grid behind the intersection test is checked against all
// pairs, the exact pair test on hand-made configurations.
#include <sdmesh/generate.h>
#include <sdmesh/io.h>
#include <sdmesh/mesh.h>
#include <sdmesh/model.h>
#include <sdmesh/validate.h>

#include <algorithm>
#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include <tbb/task_arena.h>

#include "core/predicates.h"
#include "check/self_intersection.h"
#include "test_models.h"

using namespace sdmesh;
using detail::Vec3;
using Tri = std::array<std::uint32_t, 3>;

namespace {

MeshResult mesh_of(const Model& m) {
  Options o;
  o.threads = 2;
  o.stitch = false;
  return mesh(m, o);
}

std::string first_message(const ValidationReport& v) {
  return v.messages.empty() ? std::string() : v.messages.front();
}

/// The new checks all pass, and every patch has genus 0.
void check_certificate(const Model& m, const MeshResult& r) {
  const ValidationReport v = validate(m, r);
  INFO(first_message(v));
  CHECK(v.ok());
  CHECK(v.n_nonmanifold_vertices == 0);
  CHECK(v.n_intersections == 0);
  CHECK(v.n_foreign_triangles == 0);
  CHECK(v.n_bad_euler == 0);
  CHECK(v.n_patches_with_genus == 0);
  REQUIRE(v.patch_genus.size() == m.patches.size());
  for (std::size_t p = 0; p < m.patches.size(); ++p) {
    CAPTURE(p);
    CHECK(v.patch_genus[p] == 0);
    CHECK(v.patch_euler_characteristic[p] == 2 - static_cast<long>(m.patches[p].loops.size()));
  }
}

std::vector<Vec3> points_of(const Model& m) {
  std::vector<Vec3> q;
  for (const Point3& p : m.points) q.push_back({p.x, p.y, p.z});
  return q;
}

/// The triangles around v, in no particular order.
std::vector<std::uint32_t> triangles_at(const MeshResult& r, std::uint32_t v) {
  std::vector<std::uint32_t> out;
  for (std::uint32_t t = 0; t < r.triangles.size(); ++t)
    if (std::count(r.triangles[t].begin(), r.triangles[t].end(), v)) out.push_back(t);
  return out;
}

/// An interior point whose every triangle has only interior corners of its patch
/// (so that breaking its fan touches no loop), the middle one of those in index order.
std::uint32_t deep_interior_point(const Model& m, const MeshResult& r) {
  std::vector<char> near_curve(m.n_points(), 0);
  for (const Tri& t : r.triangles) {
    const bool on_curve = m.owner[t[0]] < 0 || m.owner[t[1]] < 0 || m.owner[t[2]] < 0;
    if (on_curve)
      for (auto v : t) near_curve[v] = 1;
  }
  std::vector<std::uint32_t> deep;
  for (std::uint32_t v = 0; v < m.n_points(); ++v)
    if (m.owner[v] >= 0 && !near_curve[v]) deep.push_back(v);
  REQUIRE(!deep.empty());
  return deep[deep.size() / 2];
}

/// Removes two triangles of v's fan that share no edge (v keeps two fans).
MeshResult split_fan(const MeshResult& r, std::uint32_t v) {
  const auto around = triangles_at(r, v);
  REQUIRE(around.size() >= 4);
  const std::uint32_t first = around[0];
  std::uint32_t second = around.size();
  for (std::uint32_t t : around) {
    int shared = 0;
    for (auto a : r.triangles[first])
      shared += std::count(r.triangles[t].begin(), r.triangles[t].end(), a) ? 1 : 0;
    if (shared == 1) second = t;  // only v in common
  }
  REQUIRE(second != around.size());
  MeshResult out = r;
  for (std::uint32_t t : {std::max(first, second), std::min(first, second)}) {
    out.triangles.erase(out.triangles.begin() + t);
    out.triangle_patch.erase(out.triangle_patch.begin() + t);
  }
  return out;
}

/// Replaces interior edge (a, b), shared by triangles s and t, by the other
/// diagonal; returns false when they do not share an interior edge.
bool flip_edge(MeshResult& r, std::uint32_t s, std::uint32_t t) {
  const Tri x = r.triangles[s], y = r.triangles[t];
  for (int i = 0; i < 3; ++i) {
    const std::uint32_t a = x[i], b = x[(i + 1) % 3], c = x[(i + 2) % 3];
    for (int j = 0; j < 3; ++j) {
      if (y[j] == b && y[(j + 1) % 3] == a) {
        const std::uint32_t d = y[(j + 2) % 3];
        r.triangles[s] = {a, d, c};
        r.triangles[t] = {d, b, c};
        return true;
      }
    }
  }
  return false;
}

/// The index of a triangle with corner v.
std::uint32_t a_triangle_at(const MeshResult& r, std::uint32_t v) { return triangles_at(r, v).front(); }

/// A copy of m whose points are all owned by nobody but whose patches are one:
/// the whole mesh as patch 0, bounded by the given loops (each a closed curve).
Model one_patch(const Model& m, const std::vector<std::vector<std::uint32_t>>& loops) {
  Model out;
  out.points = m.points;
  out.owner.assign(m.n_points(), 0);
  Patch p;
  p.tag = 1;
  for (const auto& loop : loops) {
    Curve c;
    c.points = loop;
    c.points.push_back(loop.front());
    for (auto v : loop) out.owner[v] = -1;
    Loop l;
    l.curves.push_back({static_cast<std::uint32_t>(out.curves.size()), false});
    out.curves.push_back(c);
    p.loops.push_back(l);
  }
  out.patches.push_back(p);
  return out;
}

/// r with every triangle in patch 0 (the stitched mesh is consistently oriented,
/// so one patch can hold it whichever patches mesh() flipped).
MeshResult as_one_patch(const MeshResult& r) {
  MeshResult out;
  out.triangles = r.triangles;
  out.triangle_patch.assign(r.triangles.size(), 0);
  out.patches.resize(1);
  return out;
}

}  // namespace

// ---------------------------------------------------------------------------
// Passing: generators and CAD files

TEST_CASE("validate: generator models pass every check, each patch of genus 0", "[validate]") {
  struct Case {
    const char* name;
    Model model;
  };
  const std::vector<Case> cases = {
      {"torus", generate_torus(0.35)},
      {"cylinder-sphere", generate_cylinder_sphere(0.12)},
      {"cylinder-cuboid", generate_cylinder_cuboid(0.15)},
      {"sphere-cap", generate_sphere_cap(0.05)},
      {"plane-holes", generate_plane_holes(0.03, 1)},
      {"square lattice", generate_square_lattice(20, 1)},
      {"hex lattice", generate_hex_lattice(12, 1)},
  };
  for (const Case& c : cases) {
    CAPTURE(c.name);
    check_certificate(c.model, mesh_of(c.model));
  }
}

TEST_CASE("validate: CAD meshes read back pass every check (seams within a face cut open)",
          "[validate][cad]") {
  for (const char* name : {"box", "sphere", "torus", "plate", "cylinder", "cone", "fused", "bodies"}) {
    const std::string file = std::string(SDMESH_TEST_DATA) + "/cad/" + name + ".msh";
    CAPTURE(file);
    const Model m = read_model(file);
    check_certificate(m, mesh_of(m));
  }
}

TEST_CASE("validate: a plane lattice far from the origin keeps its area (regression: 1e6 offset)",
          "[validate][area]") {
  Model m = generate_square_lattice(40, 0.01);
  for (Point3& p : m.points) {
    p.x += 1e6;
    p.y += 1e6;
  }
  const MeshResult r = mesh_of(m);
  const ValidationReport v = validate(m, r);
  INFO(first_message(v));
  CHECK(v.area_matches());
  CHECK(v.ok());
  CHECK(std::abs(v.area_domain - 0.16) <= 1e-9);
  CHECK(std::abs(v.area_mesh - 0.16) <= 1e-9);
}

// ---------------------------------------------------------------------------
// Failing: broken meshes, exact counts

TEST_CASE("validate: a flipped edge breaks Delaunay (plane) and Definition 4 d) (surface)",
          "[validate][negative]") {
  for (const Model& m : {generate_plane_holes(0.05, 2), generate_sphere_cap(0.1), generate_torus(0.35)}) {
    const MeshResult good = mesh_of(m);
    REQUIRE(validate(m, good).ok());
    // An edge between two deep interior triangles of a deep interior point.
    const std::uint32_t v = deep_interior_point(m, good);
    const auto around = triangles_at(good, v);
    MeshResult bad = good;
    bool flipped = false;
    for (std::size_t i = 0; i < around.size() && !flipped; ++i)
      for (std::size_t j = i + 1; j < around.size() && !flipped; ++j) {
        bad = good;
        if (!flip_edge(bad, around[i], around[j])) continue;
        // Keep a flip whose quadrilateral is convex: only the Delaunay test fails.
        flipped = validate(m, bad).n_intersections == 0;
      }
    REQUIRE(flipped);
    const ValidationReport w = validate(m, bad);
    CAPTURE(is_plane(m), first_message(w));
    CHECK_FALSE(w.ok());
    CHECK(w.n_delaunay_violations == 1);
    CHECK(w.n_bad_orientation == 0);
    CHECK(w.n_nonmanifold_edges == 0);
    CHECK(w.n_bad_euler == 0);
  }
}

TEST_CASE("validate: a duplicated triangle meets its original", "[validate][negative]") {
  for (const Model& m : {generate_square_lattice(10, 1), generate_torus(0.35)}) {
    const MeshResult good = mesh_of(m);
    MeshResult bad = good;
    const std::uint32_t t = a_triangle_at(good, deep_interior_point(m, good));
    bad.triangles.push_back(good.triangles[t]);
    bad.triangle_patch.push_back(good.triangle_patch[t]);
    const ValidationReport w = validate(m, bad);
    CAPTURE(is_plane(m), first_message(w));
    CHECK_FALSE(w.ok());
    CHECK(w.n_intersections == 1);
    CHECK(w.n_nonmanifold_edges == 3);
    CHECK(w.n_nonmanifold_vertices == 0);
  }
}

TEST_CASE("validate: a vertex whose fan splits in two", "[validate][negative]") {
  for (const Model& m : {generate_square_lattice(10, 1), generate_torus(0.35), generate_sphere_cap(0.1)}) {
    const MeshResult good = mesh_of(m);
    const std::uint32_t v = deep_interior_point(m, good);
    const MeshResult bad = split_fan(good, v);
    const ValidationReport w = validate(m, bad);
    CAPTURE(is_plane(m), v, first_message(w));
    CHECK_FALSE(w.ok());
    CHECK(w.n_nonmanifold_vertices == 1);
    CHECK(w.n_intersections == 0);
    CHECK(w.n_lost_points == 0);
  }
}

TEST_CASE("validate: two sheets glued at one vertex by a chord triangle", "[validate][negative]") {
  // A triangle through three far-apart rim points of the (convex) cap lies inside
  // it: it meets the surface only at its corners, yet each corner gets a second fan.
  const Model m = generate_sphere_cap(0.1);
  const MeshResult good = mesh_of(m);
  std::vector<std::uint32_t> rim;
  for (std::uint32_t v = 0; v < m.n_points(); ++v)
    if (m.owner[v] < 0 && std::abs(m.points[v].z - 0.5) < 1e-9) rim.push_back(v);
  REQUIRE(rim.size() >= 9);
  MeshResult bad = good;
  bad.triangles.push_back({rim[0], rim[rim.size() / 3], rim[2 * rim.size() / 3]});
  bad.triangle_patch.push_back(0);
  const ValidationReport w = validate(m, bad);
  INFO(first_message(w));
  CHECK_FALSE(w.ok());
  CHECK(w.n_nonmanifold_vertices == 3);
  CHECK(w.n_intersections == 0);
  // Patch 0 gains the face, three edges and the corners it lacked: its Euler
  // characteristic no longer matches, and with non-manifold vertices an even gap
  // would be no genus either.
  CHECK(w.n_bad_euler == 1);
  CHECK(w.n_patches_with_genus == 0);
}

TEST_CASE("validate: a triangle crossing the surface far from its place in the list",
          "[validate][negative]") {
  // Across the torus's hole through the tube on both sides: the outer equator
  // points nearest angle 0 and 180 degrees, and a point of the inner equator.
  const Model m = generate_torus(0.35);
  const MeshResult good = mesh_of(m);
  auto nearest = [&m](double x, double y, double z) {
    std::uint32_t best = 0;
    double d = HUGE_VAL;
    for (std::uint32_t v = 0; v < m.n_points(); ++v) {
      const Point3& p = m.points[v];
      const double e = (p.x - x) * (p.x - x) + (p.y - y) * (p.y - y) + (p.z - z) * (p.z - z);
      if (e < d) d = e, best = v;
    }
    return best;
  };
  MeshResult bad = good;
  bad.triangles.push_back({nearest(3, 0, 0), nearest(0, 1, 0), nearest(-3, 0, 0)});
  bad.triangle_patch.push_back(0);
  const ValidationReport w = validate(m, bad);
  // The exact count: every pair, by the exact test.
  const auto P = points_of(m);
  std::size_t expected = 0;
  const std::uint32_t added = static_cast<std::uint32_t>(bad.triangles.size() - 1);
  for (std::uint32_t t = 0; t < added; ++t)
    expected += detail::triangles_meet_improperly(P, bad.triangles[t], bad.triangles[added], false) ? 1 : 0;
  CAPTURE(first_message(w), expected);
  CHECK(expected >= 4);  // it pierces the tube wall at least four times
  CHECK_FALSE(w.ok());
  CHECK(w.n_intersections == expected);
}

TEST_CASE("validate: an overlapping triangle in the plane", "[validate][negative]") {
  // The lattice cell (4, 4): its triangle with the other diagonal overlaps both of
  // the cell's triangles (or is one of them, then a duplicate).
  const Model m = generate_square_lattice(10, 1);
  const MeshResult good = mesh_of(m);
  auto id = [](std::uint32_t i, std::uint32_t j) { return j * 11 + i; };
  REQUIRE(m.points[id(4, 4)].x == 4);
  REQUIRE(m.points[id(4, 4)].y == 4);
  const Tri extra = {id(4, 4), id(5, 4), id(5, 5)};
  bool present = false;
  for (const Tri& t : good.triangles) {
    Tri a = t, b = extra;
    std::sort(a.begin(), a.end());
    std::sort(b.begin(), b.end());
    present = present || a == b;
  }
  MeshResult bad = good;
  bad.triangles.push_back(extra);
  bad.triangle_patch.push_back(0);
  const ValidationReport w = validate(m, bad);
  INFO(first_message(w));
  CHECK_FALSE(w.ok());
  CHECK(w.n_intersections == (present ? 1u : 2u));
}

TEST_CASE("validate: a triangle assigned to the wrong patch", "[validate][negative]") {
  // Surface: a torus triangle with an interior point; plane: two lattices side by side.
  const Model torus = generate_torus(0.35);
  const Model planes = test::concatenate(generate_square_lattice(6, 1), test::shifted(generate_square_lattice(6, 1), 10));
  for (const Model* m : {&torus, &planes}) {
    const MeshResult good = mesh_of(*m);
    REQUIRE(validate(*m, good).ok());
    const std::uint32_t v = deep_interior_point(*m, good);
    const std::uint32_t t = a_triangle_at(good, v);
    MeshResult bad = good;
    bad.triangle_patch[t] = (good.triangle_patch[t] + 1) % m->patches.size();
    const ValidationReport w = validate(*m, bad);
    CAPTURE(is_plane(*m), first_message(w));
    CHECK_FALSE(w.ok());
    CHECK(w.n_foreign_triangles == 1);
  }
}

TEST_CASE("validate: a patch with the wrong Euler characteristic", "[validate][negative][euler]") {
  SECTION("one triangle removed: an odd gap (surface and plane)") {
    for (const Model& m : {generate_torus(0.35), generate_square_lattice(10, 1)}) {
      const MeshResult good = mesh_of(m);
      const std::uint32_t t = a_triangle_at(good, deep_interior_point(m, good));
      MeshResult bad = good;
      const std::uint32_t p = good.triangle_patch[t];
      bad.triangles.erase(bad.triangles.begin() + t);
      bad.triangle_patch.erase(bad.triangle_patch.begin() + t);
      const ValidationReport w = validate(m, bad);
      CAPTURE(is_plane(m), first_message(w));
      CHECK_FALSE(w.ok());
      CHECK(w.n_bad_euler == 1);
      CHECK(w.patch_genus[p] == -1);
      CHECK(w.patch_euler_characteristic[p] == 2 - static_cast<long>(m.patches[p].loops.size()) - 1);
    }
  }
  SECTION("two disks in one patch of two loops: above 2 - L") {
    const Model a = generate_square_lattice(5, 1);
    Model m = test::concatenate(a, test::shifted(a, 10));
    for (auto& o : m.owner)
      if (o == 1) o = 0;
    m.patches[0].loops.push_back(m.patches[1].loops[0]);
    m.patches.pop_back();
    const MeshResult two = mesh_of(test::concatenate(a, test::shifted(a, 10)));
    MeshResult r = two;
    std::fill(r.triangle_patch.begin(), r.triangle_patch.end(), 0u);
    r.patches.resize(1);
    const ValidationReport w = validate(m, r);
    INFO(first_message(w));
    CHECK(w.patch_euler_characteristic[0] == 2);
    CHECK(w.n_bad_euler == 1);
    CHECK_FALSE(w.ok());
    CHECK(w.area_matches());
    CHECK(w.n_intersections == 0);
    CHECK(w.n_nonmanifold_vertices == 0);
  }
}

TEST_CASE("validate: a patch of genus 1 is reported, not refused", "[validate][euler]") {
  // The whole torus as one patch with a hole where one triangle was: one loop,
  // V - E + F = -1 = 2 - 2*1 - 1.
  const Model torus = generate_torus(0.35);
  MeshResult r = as_one_patch(mesh_of(torus));
  REQUIRE(r.triangles.size() > 100);
  const Tri hole = r.triangles[r.triangles.size() / 2];
  r.triangles.erase(r.triangles.begin() + static_cast<std::ptrdiff_t>(r.triangles.size() / 2));
  r.triangle_patch.pop_back();
  const Model m = one_patch(torus, {{hole[0], hole[2], hole[1]}});
  const ValidationReport w = validate(m, r);
  INFO(first_message(w));
  CHECK(w.patch_euler_characteristic[0] == -1);
  CHECK(w.patch_genus[0] == 1);
  CHECK(w.n_patches_with_genus == 1);
  CHECK(w.n_bad_euler == 0);
  CHECK(w.n_open_interior_edges == 0);
  CHECK(w.n_missing_boundary == 0);
  CHECK(w.n_nonmanifold_vertices == 0);
  CHECK(w.n_intersections == 0);
  CHECK(w.euler_characteristic == -1);
}

TEST_CASE("validate: sharp edges are reported, folds over 150 degrees refused", "[validate][folds]") {
  // A square folded along edge 0-1 so that the triangles' normals are alpha apart.
  for (const double alpha : {20.0, 130.0, 160.0}) {
    CAPTURE(alpha);
    const double a = alpha * M_PI / 180;
    Model m;
    m.points = {{0, 0, 0}, {1, 0, 0}, {0.5, 1, 0}, {0.5, -std::cos(a), std::sin(a)}};
    m.owner = {-1, -1, -1, -1};
    m.curves.push_back({{1, 2, 0, 3, 1}});
    Patch p;
    p.loops.push_back({{{0, false}}});
    m.patches.push_back(p);
    MeshResult r;
    r.triangles = {{0, 1, 2}, {1, 0, 3}};
    r.triangle_patch = {0, 0};
    const ValidationReport w = validate(m, r);
    INFO(first_message(w));
    CHECK(w.n_sharp_edges == (alpha > 120 ? 1u : 0u));
    CHECK(w.n_folds == (alpha > 150 ? 1u : 0u));
    CHECK(w.ok() == (alpha <= 150));
    CHECK(w.n_bad_euler == 0);
    CHECK(w.n_intersections == 0);
  }
}

// ---------------------------------------------------------------------------
// The intersection test itself

TEST_CASE("self-intersections: the grid finds what all pairs find", "[validate][intersections]") {
  // Meshes with crossing triangles added: a spike out of the sphere cap and
  // chords across the torus, the grid against the quadratic loop.
  const Model torus = generate_torus(0.35), cap = generate_sphere_cap(0.15);
  for (const Model* m : {&torus, &cap}) {
    MeshResult r = mesh_of(*m);
    const std::uint32_t n = static_cast<std::uint32_t>(m->n_points());
    for (std::uint32_t k = 0; k < 6; ++k) r.triangles.push_back({(k * 37) % n, (k * 101 + 13) % n, (k * 211 + 7) % n});
    const auto P = points_of(*m);
    std::size_t expected = 0;
    for (std::uint32_t s = 0; s < r.triangles.size(); ++s) {
      const auto& S = r.triangles[s];
      if (detail::is_degenerate_triangle(P[S[0]], P[S[1]], P[S[2]])) continue;
      for (std::uint32_t t = s + 1; t < r.triangles.size(); ++t) {
        const auto& T = r.triangles[t];
        if (detail::is_degenerate_triangle(P[T[0]], P[T[1]], P[T[2]])) continue;
        expected += detail::triangles_meet_improperly(P, S, T, false) ? 1 : 0;
      }
    }
    const auto found = detail::find_self_intersections(P, r.triangles, false);
    CAPTURE(expected);
    if (m == &torus) CHECK(expected > 0);  // chords of the convex cap may meet nothing
    CHECK(found.n_pairs == expected);
  }
}

TEST_CASE("self-intersections: the exact pair test on hand-made configurations", "[validate][intersections]") {
  // Points: a unit triangle in z = 0 and others placed around it.
  const std::vector<Vec3> P = {
      {0, 0, 0},        {1, 0, 0},     {0, 1, 0},          // 0-2: the base triangle
      {0.2, 0.2, -1},   {0.2, 0.2, 1}, {3, 3, 1},          // 3-5: a triangle piercing it
      {0.25, 0.25, 0},  {2, 2, 1},     {2, -2, 1},         // 6-8: a corner touching its face
      {0.5, -1, 0},     {0.5, 1, 0.0}, {0.3, 0.3, 0},      // 9-11: coplanar points
      {0.5, 0.5, 1},    {0.2, 0.2, 0.5}, {5, 5, 5},        // 12-14
      {0.1, 0.1, 1e-300}};                                // 15: just above the plane
  const Tri base = {0, 1, 2};
  auto meets = [&P](const Tri& s, const Tri& t) { return detail::triangles_meet_improperly(P, s, t, false); };
  CHECK(meets(base, {3, 4, 5}));       // pierces the interior
  CHECK(meets(base, {6, 7, 8}));       // a corner on the face (T-junction)
  CHECK_FALSE(meets(base, {12, 14, 5}));  // above, apart
  CHECK(meets(base, {0, 1, 2}));       // the same triangle
  CHECK(meets(base, {1, 0, 11}));      // shares edge 0-1, coplanar, same side: overlap
  CHECK_FALSE(meets(base, {1, 0, 9}));  // shares edge 0-1, coplanar, other side
  CHECK_FALSE(meets(base, {1, 0, 12}));  // shares edge 0-1, bent up
  CHECK(meets(base, {0, 3, 4}));       // shares corner 0, its far edge 3-4 pierces
  CHECK_FALSE(meets(base, {0, 12, 14}));  // shares corner 0, leans away
  CHECK(meets(base, {0, 11, 10}));     // shares corner 0, coplanar, overlapping
  CHECK_FALSE(meets(base, {0, 4, 13}));  // shares corner 0, both other corners above
  CHECK(meets(base, {6, 15, 12}));     // corner 6 on the face, the rest above: touches
  CHECK_FALSE(meets(base, {15, 7, 8}));  // 1e-300 above the face: apart, exactly
  CHECK(detail::is_degenerate_triangle(P[0], P[6], P[11]));
  CHECK_FALSE(detail::is_degenerate_triangle(P[0], P[1], P[15]));
}

namespace {

// Every field of the report, messages included, as one comparable text.
std::string report_text(const ValidationReport& v) {
  std::string s;
  for (const ValidationCount& c : validation_counts(v)) s += std::string(c.key) + "=" + std::to_string(c.count) + " ";
  s += "sharp=" + std::to_string(v.n_sharp_edges) + " genus=" + std::to_string(v.n_patches_with_genus) +
       " chi=" + std::to_string(v.euler_characteristic) + " free=" + std::to_string(v.n_free_edges) +
       " min=" + std::to_string(v.min_angle_deg) + " p01=" + std::to_string(v.angle_p01_deg) +
       " area=" + std::to_string(v.area_mesh) + "/" + std::to_string(v.area_domain) + "\n";
  for (std::size_t p = 0; p < v.patch_genus.size(); ++p)
    s += std::to_string(v.patch_euler_characteristic[p]) + "," + std::to_string(v.patch_genus[p]) + "," +
         std::to_string(v.patch_min_angle_deg[p]) + "," + std::to_string(v.patch_delaunay_violations[p]) + " ";
  for (const std::string& m : v.messages) s += "\n" + m;
  return s;
}

ValidationReport validate_on(int threads, const Model& m, const MeshResult& r, const ValidateOptions& o = {}) {
  tbb::task_arena arena(threads);
  ValidationReport v;
  arena.execute([&] { v = validate(m, r, o); });
  return v;
}

}  // namespace

TEST_CASE("validate: the same report at 1, 2 and 4 threads, on broken meshes with many findings",
          "[validate][threads]") {
  // Enough triangles for many blocks of every pass; broken on purpose in several
  // ways at once, so that every kind of message competes for the first 20.
  for (const char* which : {"plane", "surface"}) {
    CAPTURE(which);
    const Model m = std::string(which) == "plane" ? generate_plane_holes(0.006, 3)
                                                  : generate_sphere_cap(sphere_cap_rho_for_triangles(100000));
    MeshResult r = mesh_of(m);
    REQUIRE(r.triangles.size() > 50000);
    REQUIRE(validate(m, r).ok());
    const std::uint32_t n = static_cast<std::uint32_t>(m.n_points());
    std::uint64_t seed = 11;
    auto next = [&seed] { return (seed = seed * 6364136223846793005ull + 1442695040888963407ull) >> 33; };
    for (std::size_t t = 5; t < r.triangles.size(); t += 97) r.triangles[t][next() % 3] = static_cast<std::uint32_t>(next() % n);
    for (std::size_t t = 0; t < r.triangles.size(); t += 1013) r.triangles.push_back(r.triangles[t]);
    r.triangle_patch.resize(r.triangles.size(), 0);
    r.triangles.erase(r.triangles.begin() + 1000, r.triangles.begin() + 1050);
    r.triangle_patch.erase(r.triangle_patch.begin() + 1000, r.triangle_patch.begin() + 1050);
    const ValidationReport one = validate_on(1, m, r);
    CHECK_FALSE(one.ok());
    CHECK(one.n_intersections > 100);
    CHECK(one.messages.size() == 20);
    CHECK(report_text(validate_on(2, m, r)) == report_text(one));
    CHECK(report_text(validate_on(4, m, r)) == report_text(one));
  }
}

TEST_CASE("validate: progress moves through the passes, never back, and ends at 1", "[validate][progress]") {
  const Model m = generate_sphere_cap(sphere_cap_rho_for_triangles(100000));
  const MeshResult r = mesh_of(m);
  for (int threads : {1, 2}) {
    CAPTURE(threads);
    std::vector<double> seen;
    ValidateOptions o;
    o.progress = [&seen](double f) { seen.push_back(f); };
    const ValidationReport v = validate_on(threads, m, r, o);
    CHECK(v.ok());
    REQUIRE(seen.size() >= 10);  // some calls between the start and the end
    CHECK(std::is_sorted(seen.begin(), seen.end()));
    CHECK(seen.front() > 0);
    CHECK(seen.back() == 1.0);
    CHECK(std::count_if(seen.begin(), seen.end(), [](double f) { return f > 0.2 && f < 0.8; }) > 0);
    CHECK(seen.size() <= 1001);
  }
}
