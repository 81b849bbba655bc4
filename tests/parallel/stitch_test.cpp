// stitch() (parallel/stitch.cpp): the per-patch triangles of mesh() become one
// OpenMesh half-edge mesh; orientation is made consistent across seams, patches
// that disagree are flipped, Moebius-like patch graphs and refused faces throw.
#include <sdmesh/error.h>
#include <sdmesh/generate.h>
#include <sdmesh/mesh.h>
#include <sdmesh/model.h>
#include <sdmesh/openmesh.h>
#include <sdmesh/validate.h>

#include <algorithm>
#include <array>
#include <catch2/catch.hpp>
#include <cstdint>
#include <string>
#include <vector>

#include "trimesh_checks.h"

using namespace sdmesh;
using test::euler;
using test::n_boundary_halfedges;

namespace {

// Closed and consistently oriented: every halfedge has a face, and its opposite
// lies in another face (so every edge has exactly two faces, run both ways).
bool closed_and_consistent(const TriMesh& mesh) {
  for (auto h : mesh.halfedges()) {
    const auto f = mesh.face_handle(h), g = mesh.opposite_face_handle(h);
    if (!f.is_valid() || !g.is_valid() || f == g) return false;
  }
  return true;
}

// Six times the signed volume enclosed (positive for outward normals).
double signed_volume6(const Model& model, const MeshResult& result) {
  double v = 0;
  for (const auto& t : result.triangles) {
    const Point3 &a = model.points[t[0]], &b = model.points[t[1]], &c = model.points[t[2]];
    v += a.x * (b.y * c.z - b.z * c.y) - a.y * (b.x * c.z - b.z * c.x) +
         a.z * (b.x * c.y - b.y * c.x);
  }
  return v;
}

// Reverses the triangles of patch p: what meshing p with the opposite orientation
// gives (check_model() rejects a model whose loops are reversed, as its seams would
// then be used twice the same way, so the model cannot be edited instead).
void reverse_patch(MeshResult& result, std::uint32_t p) {
  for (std::size_t t = 0; t < result.triangles.size(); ++t) {
    if (result.triangle_patch[t] == p) std::swap(result.triangles[t][0], result.triangles[t][1]);
  }
}

void check_common(const Model& model, const MeshResult& result, const TriMesh& mesh) {
  REQUIRE(mesh.n_vertices() == model.n_points());
  REQUIRE(mesh.n_faces() == result.triangles.size());
  OpenMesh::FPropHandleT<int> tag;
  OpenMesh::VPropHandleT<bool> curve;
  REQUIRE(mesh.get_property_handle(tag, "patch_tag"));
  REQUIRE(mesh.get_property_handle(curve, "curve_point"));
  for (auto f : mesh.faces()) {
    const auto t = static_cast<std::size_t>(f.idx());
    REQUIRE(mesh.property(tag, f) == model.patches[result.triangle_patch[t]].tag);
    auto fv = mesh.cfv_iter(f);
    // Faces keep result order and vertex order (up to rotation).
    std::array<std::uint32_t, 3> got{};
    for (int k = 0; k < 3; ++k, ++fv) got[k] = static_cast<std::uint32_t>(fv->idx());
    const auto& want = result.triangles[t];
    bool same = false;
    for (int r = 0; r < 3; ++r)
      same = same || (got[0] == want[r] && got[1] == want[(r + 1) % 3] && got[2] == want[(r + 2) % 3]);
    REQUIRE(same);
  }
  for (auto v : mesh.vertices())
    REQUIRE(mesh.property(curve, v) == (model.owner[static_cast<std::size_t>(v.idx())] == -1));
}

// A two-patch model for hand-made results (stitch() works on indices only): tags
// 7 and 9, every point a curve point.
Model two_patch_model(std::size_t n_points = 5) {
  Model model;
  model.points.resize(n_points);
  for (std::size_t i = 0; i < n_points; ++i) model.points[i] = {double(i), double(i * i % 3), 0};
  model.owner.assign(n_points, -1);
  model.patches.resize(2);
  model.patches[0].tag = 7;
  model.patches[1].tag = 9;
  model.source.file = "strip.mpc";
  return model;
}

MeshResult result_of(std::vector<std::array<std::uint32_t, 3>> tris, std::vector<std::uint32_t> patch) {
  MeshResult r;
  r.triangles = std::move(tris);
  r.triangle_patch = std::move(patch);
  return r;
}

}  // namespace

TEST_CASE("stitch: consistent closed and open generated surfaces", "[stitch]") {
  struct Case {
    const char* name;
    Model model;
    bool closed;
    long chi;
  };
  std::vector<Case> cases;
  cases.push_back({"torus", generate_torus(0.35), true, 0});
  cases.push_back({"cylinder_cuboid", generate_cylinder_cuboid(0.15), true, 2});
  cases.push_back({"sphere_cap", generate_sphere_cap(0.2), false, 1});
  for (auto& c : cases) {
    INFO(c.name);
    MeshResult result = mesh(c.model);
    const auto before = result.triangles;
    StitchReport report;
    report.flipped_patches = {42};  // cleared by stitch
    const TriMesh m = stitch(c.model, result, &report);
    CHECK(report.flipped_patches.empty());
    CHECK(result.triangles == before);
    check_common(c.model, result, m);
    CHECK(euler(m) == c.chi);
    CHECK(m.has_face_normals());
    if (c.closed) {
      CHECK(n_boundary_halfedges(m) == 0);
      CHECK(closed_and_consistent(m));
      CHECK(signed_volume6(c.model, result) > 0);
    } else {
      CHECK(n_boundary_halfedges(m) > 0);
    }
    CHECK(validate(c.model, result).n_nonmanifold_edges == 0);
  }
}

TEST_CASE("stitch: a torus patch meshed the other way round is flipped back", "[stitch]") {
  const Model model = generate_torus(0.35);
  const MeshResult original = mesh(model);
  for (std::uint32_t p : {0u, 3u, 6u}) {
    INFO("reversed patch " << p);
    MeshResult result = original;
    reverse_patch(result, p);
    CHECK(signed_volume6(model, result) > 0);  // 7 of 8 patches outward
    StitchReport report;
    const TriMesh m = stitch(model, result, &report);
    REQUIRE(report.flipped_patches == std::vector<std::uint32_t>{p});
    check_common(model, result, m);
    CHECK(n_boundary_halfedges(m) == 0);
    CHECK(closed_and_consistent(m));
    CHECK(euler(m) == 0);
    CHECK(signed_volume6(model, result) > 0);
    // Flipped back by swapping two other indices: the same triangles, rotated.
    for (std::size_t t = 0; t < result.triangles.size(); ++t) {
      auto a = result.triangles[t], b = original.triangles[t];
      std::rotate(a.begin(), std::min_element(a.begin(), a.end()), a.end());
      std::rotate(b.begin(), std::min_element(b.begin(), b.end()), b.end());
      REQUIRE(a == b);
    }
    // The flipped result is manifold and oriented across every edge.
    const ValidationReport v = validate(model, result);
    CHECK(v.n_nonmanifold_edges == 0);
    CHECK(v.n_open_interior_edges == 0);
  }
}

TEST_CASE("stitch: the smaller-area side is flipped, ties keep the lower patch", "[stitch]") {
  // Issue 11: the side with the larger area keeps its orientation (it used to be the
  // side with more triangles).
  SECTION("patch 1 has the larger area: patch 0 is flipped") {
    const Model model = two_patch_model();  // areas 1 and 2.5, two triangles each
    MeshResult r = result_of({{0, 1, 2}, {1, 3, 2}, {3, 2, 4}, {0, 1, 4}}, {0, 0, 1, 1});
    StitchReport report;
    const TriMesh m = stitch(model, r, &report);
    CHECK(report.flipped_patches == std::vector<std::uint32_t>{0});
    CHECK(r.triangles[0] == std::array<std::uint32_t, 3>{0, 2, 1});
    CHECK(r.triangles[1] == std::array<std::uint32_t, 3>{1, 2, 3});
    CHECK(r.triangles[2] == std::array<std::uint32_t, 3>{3, 2, 4});
    REQUIRE(r.parts.size() == 1);
    CHECK_FALSE(r.parts[0].closed);
    CHECK(r.parts[0].reason == FlipReason::seams);
    CHECK(r.parts[0].area == 3.5);
    check_common(model, r, m);
  }
  SECTION("patch 0 has fewer triangles but the larger area: patch 1 is flipped") {
    Model model = two_patch_model();
    model.points = {{0.5, -10, 0}, {0, 0, 0}, {1, 0, 0}, {0.5, 0.3, 0}, {1, 0.5, 0}};
    MeshResult r = result_of({{0, 1, 2}, {1, 2, 3}, {2, 4, 3}}, {0, 1, 1});
    StitchReport report;
    const TriMesh m = stitch(model, r, &report);
    CHECK(report.flipped_patches == std::vector<std::uint32_t>{1});
    CHECK(r.triangles[0] == std::array<std::uint32_t, 3>{0, 1, 2});
    CHECK(r.triangles[1] == std::array<std::uint32_t, 3>{1, 3, 2});
    check_common(model, r, m);
  }
  SECTION("tie: patch 1 is flipped") {
    Model model = two_patch_model(4);
    model.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};  // two triangles of area 1/2
    MeshResult r = result_of({{0, 1, 2}, {1, 2, 3}}, {0, 1});
    StitchReport report;
    const TriMesh m = stitch(model, r, &report);
    CHECK(report.flipped_patches == std::vector<std::uint32_t>{1});
    CHECK(r.triangles[0] == std::array<std::uint32_t, 3>{0, 1, 2});
    CHECK(r.triangles[1] == std::array<std::uint32_t, 3>{1, 3, 2});
    check_common(model, r, m);
  }
  SECTION("patch 0 has the smaller area: patch 0 is flipped") {
    const Model model = two_patch_model(6);
    MeshResult r = result_of({{0, 1, 2}, {1, 2, 3}, {0, 5, 2}}, {0, 1, 1});
    StitchReport report;
    const TriMesh m = stitch(model, r, &report);
    CHECK(report.flipped_patches == std::vector<std::uint32_t>{0});
    CHECK(r.triangles[0] == std::array<std::uint32_t, 3>{0, 2, 1});
    check_common(model, r, m);
  }
  SECTION("already consistent, no report asked") {
    const Model model = two_patch_model();
    MeshResult r = result_of({{0, 1, 2}, {1, 3, 2}, {2, 3, 4}, {1, 0, 4}}, {0, 0, 1, 1});
    const auto before = r.triangles;
    const TriMesh m = stitch(model, r);
    CHECK(r.triangles == before);
    check_common(model, r, m);
  }
}

TEST_CASE("stitch: a Moebius-like patch graph is an InputError", "[stitch]") {
  // Seam 2-3 runs opposite ways (keep), seam 0-1 the same way (flip): no orientation.
  const Model model = two_patch_model();
  MeshResult r = result_of({{0, 1, 2}, {1, 3, 2}, {2, 3, 4}, {0, 1, 4}}, {0, 0, 1, 1});
  try {
    stitch(model, r);
    FAIL("no InputError");
  } catch (const InputError& e) {
    CHECK(e.file() == "strip.mpc");
    const std::string what = e.what();
    CHECK(what.find("cannot be oriented consistently") != std::string::npos);
    CHECK(what.find("patches 0 and 1") != std::string::npos);
    CHECK(what.find("across seam ") != std::string::npos);
  }
}

TEST_CASE("stitch: a face OpenMesh refuses is a MeshError, never dropped", "[stitch]") {
  Model model = two_patch_model();
  model.patches.resize(3);
  SECTION("three faces on one edge") {
    MeshResult r = result_of({{0, 1, 2}, {1, 0, 3}, {1, 0, 4}}, {0, 1, 2});
    try {
      stitch(model, r);
      FAIL("no MeshError");
    } catch (const MeshError& e) {
      CHECK(e.patch() == 2);
      CHECK(std::string(e.what()).find("OpenMesh refused face 2 (1 0 4) of patch 2") !=
            std::string::npos);
    }
  }
  SECTION("a repeated vertex") {
    MeshResult r = result_of({{0, 1, 2}, {3, 3, 4}}, {0, 1});
    CHECK_THROWS_AS(stitch(model, r), MeshError);
  }
  SECTION("a result that does not fit the model") {
    MeshResult r = result_of({{0, 1, 9}}, {0});
    CHECK_THROWS_AS(stitch(model, r), InputError);
  }
}
