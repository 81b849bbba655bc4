// The bulk half-edge construction (parallel/stitch.cpp, build_in_bulk) against
// OpenMesh's own add_face on the same faces: the same faces and vertex cycles, the
// same edges, boundary flags and boundary loops, every half-edge link consistent;
// and non-manifold faces make it step aside (null) so add_face names the face.
#include <sdmesh/error.h>
#include <sdmesh/generate.h>
#include <sdmesh/mesh.h>
#include <sdmesh/trimesh.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <map>
#include <set>
#include <vector>

#include "parallel/stitch.h"
#include "test_models.h"

using namespace sdmesh;
using sdmesh::test::concatenate;
using sdmesh::test::reverse_loops;
using sdmesh::test::shifted;

namespace {

std::vector<int> face_cycle(const TriMesh& m, TriMesh::FaceHandle f) {
  std::vector<int> v;
  for (auto it = m.cfv_iter(f); it.is_valid(); ++it) v.push_back(it->idx());
  std::rotate(v.begin(), std::min_element(v.begin(), v.end()), v.end());
  return v;
}

std::set<std::pair<int, int>> edges(const TriMesh& m) {
  std::set<std::pair<int, int>> e;
  for (auto eh : m.edges()) {
    const int a = m.from_vertex_handle(m.halfedge_handle(eh, 0)).idx();
    const int b = m.to_vertex_handle(m.halfedge_handle(eh, 0)).idx();
    e.insert({std::min(a, b), std::max(a, b)});
  }
  return e;
}

// Every link consistent, as OpenMesh's own operations expect.
void check_links(const TriMesh& m) {
  for (auto h : m.halfedges()) {
    REQUIRE(m.opposite_halfedge_handle(m.opposite_halfedge_handle(h)) == h);
    REQUIRE(m.to_vertex_handle(h) == m.from_vertex_handle(m.next_halfedge_handle(h)));
    REQUIRE(m.prev_halfedge_handle(m.next_halfedge_handle(h)) == h);
    REQUIRE(m.face_handle(m.next_halfedge_handle(h)) == m.face_handle(h));
  }
  for (auto v : m.vertices()) {
    if (m.is_isolated(v)) continue;
    const auto h = m.halfedge_handle(v);
    REQUIRE(m.from_vertex_handle(h) == v);
    // A boundary vertex's half-edge is its boundary half-edge.
    bool boundary = false;
    for (auto oh = m.cvoh_iter(v); oh.is_valid(); ++oh) boundary = boundary || m.is_boundary(*oh);
    REQUIRE(m.is_boundary(h) == boundary);
  }
}

std::size_t boundary_loops(const TriMesh& m) {
  std::set<int> seen;
  std::size_t loops = 0;
  for (auto h : m.halfedges()) {
    if (!m.is_boundary(h) || seen.count(h.idx())) continue;
    ++loops;
    auto g = h;
    do {
      seen.insert(g.idx());
      g = m.next_halfedge_handle(g);
    } while (g != h);
  }
  return loops;
}

void compare(const Model& model, const MeshResult& r, std::shared_ptr<TriMesh> bulk) {
  REQUIRE(bulk);
  const auto ref = detail::build_by_add_face(model, r);
  REQUIRE(bulk->n_vertices() == ref->n_vertices());
  REQUIRE(bulk->n_faces() == ref->n_faces());
  REQUIRE(bulk->n_edges() == ref->n_edges());
  for (auto f : ref->faces()) REQUIRE(face_cycle(*bulk, f) == face_cycle(*ref, f));
  REQUIRE(edges(*bulk) == edges(*ref));
  for (auto v : ref->vertices()) {
    REQUIRE(bulk->point(v) == ref->point(v));
    REQUIRE(bulk->is_boundary(v) == ref->is_boundary(v));
    REQUIRE(bulk->valence(v) == ref->valence(v));
  }
  check_links(*bulk);
  REQUIRE(boundary_loops(*bulk) == boundary_loops(*ref));
  OpenMesh::FPropHandleT<int> tb, tr;
  REQUIRE(bulk->get_property_handle(tb, "patch_tag"));
  REQUIRE(ref->get_property_handle(tr, "patch_tag"));
  for (auto f : ref->faces()) {
    REQUIRE(bulk->property(tb, f) == ref->property(tr, f));
    REQUIRE((bulk->normal(f) - ref->normal(f)).norm() < 1e-12);
  }
}

// What mesh() does: each patch's topology from its triangles as the mesher made them
// (the flipped patches' triangles reversed back), then assemble() with the flips.
std::shared_ptr<TriMesh> assemble_unflipped(const Model& model, const MeshResult& r) {
  const std::size_t P = model.patches.size();
  std::vector<char> flip(P, 0);
  for (auto p : r.flipped_patches) flip[p] = 1;
  std::vector<detail::PatchTopology> topology(P);
  std::size_t f = 0;
  for (std::uint32_t p = 0; p < P; ++p) {
    std::vector<std::array<std::uint32_t, 3>> tris;
    const std::size_t first = f;
    for (; f < r.triangles.size() && r.triangle_patch[f] == p; ++f) {
      auto t = r.triangles[f];
      if (flip[p]) std::swap(t[1], t[2]);
      tris.push_back(t);
    }
    std::vector<std::uint32_t> global;
    for (const auto& t : tris) global.insert(global.end(), t.begin(), t.end());
    std::sort(global.begin(), global.end());
    global.erase(std::unique(global.begin(), global.end()), global.end());
    for (auto& t : tris)
      for (auto& v : t)
        v = static_cast<std::uint32_t>(std::lower_bound(global.begin(), global.end(), v) - global.begin());
    topology[p] = detail::patch_topology(tris, std::move(global), model.points);
    topology[p].face_offset = static_cast<std::uint32_t>(first);
    REQUIRE(topology[p].ok);
  }
  REQUIRE(f == r.triangles.size());
  auto mesh = detail::assemble(model, r, topology, flip);
  REQUIRE(mesh);
  return mesh;
}

}  // namespace

TEST_CASE("bulk half-edge construction equals add_face", "[stitch][trimesh]") {
  for (const Model& m : {generate_torus(0.3), generate_sphere_cap(0.1), generate_cylinder_sphere(0.15),
                         generate_cylinder_cuboid(0.25), generate_plane_holes(0.05, 2)}) {
    Options o;
    o.stitch = false;
    const MeshResult r = mesh(m, o);
    compare(m, r, detail::build_in_bulk(m, r));
  }
}

// mesh()'s own assembly: each patch's half-edges built by its task before the
// orientation is known, then flipped on the fly. Loops reversed on purpose (so that
// patches flip), two bodies, an open surface, at 1 and 2 threads.
TEST_CASE("mesh() assembles the same half-edge mesh as add_face, flipped patches included",
          "[stitch][trimesh][parallel]") {
  Model torus = generate_torus(0.3);
  reverse_loops(torus, 0);
  reverse_loops(torus, 3);
  Model cylinder = generate_cylinder_sphere(0.15);
  reverse_loops(cylinder, 1);
  Model cap = generate_sphere_cap(0.1);
  reverse_loops(cap, 2);
  const Model two_bodies = concatenate(torus, shifted(generate_cylinder_cuboid(0.25), 10));
  const Model plane = generate_plane_holes(0.05, 2);
  for (const Model* m : std::vector<const Model*>{&torus, &cylinder, &cap, &two_bodies, &plane}) {
    for (int threads : {1, 2}) {
      Options o;
      o.threads = threads;
      const MeshResult r = mesh(*m, o);
      if (m != &plane) CHECK_FALSE(r.flipped_patches.empty());
      compare(*m, r, r.mesh);
      // Bulk construction from the final triangles gives the same mesh too.
      compare(*m, r, detail::build_in_bulk(*m, r));
      // And assemble() itself, from topologies of the triangles before the flip, must
      // not step aside to add_face (which would hide a wrong flip).
      compare(*m, r, assemble_unflipped(*m, r));
    }
  }
}

TEST_CASE("bulk construction steps aside for faces that are no manifold", "[stitch][trimesh]") {
  Model m;
  m.points.resize(7);
  m.owner.assign(7, -1);
  m.patches.resize(1);
  auto result_of = [](std::vector<std::array<std::uint32_t, 3>> t) {
    MeshResult r;
    r.triangles = std::move(t);
    r.triangle_patch.assign(r.triangles.size(), 0);
    return r;
  };
  // A directed edge twice, a repeated vertex, two fans meeting at vertex 0 (a bow
  // tie), and a vertex with two boundary gaps.
  CHECK_FALSE(detail::build_in_bulk(m, result_of({{0, 1, 2}, {0, 1, 3}})));
  CHECK_FALSE(detail::build_in_bulk(m, result_of({{0, 1, 1}})));
  CHECK_FALSE(detail::build_in_bulk(m, result_of({{0, 1, 2}, {0, 3, 4}})));
  CHECK_THROWS_AS(detail::build_trimesh(m, result_of({{0, 1, 2}, {0, 1, 3}})), MeshError);
  // Across patches: patch 1 runs 2 -> 0 along patch 0's chord 0-2 (the edge would
  // be there twice), and patch 1 closes a second fan at vertex 0.
  m.patches.resize(2);
  MeshResult chord = result_of({{0, 1, 2}, {0, 2, 3}, {0, 4, 2}});
  chord.triangle_patch = {0, 0, 1};
  CHECK_FALSE(detail::build_in_bulk(m, chord));
  MeshResult second_fan = result_of({{0, 1, 2}, {0, 3, 4}});
  second_fan.triangle_patch = {0, 1};
  CHECK_FALSE(detail::build_in_bulk(m, second_fan));
  // An isolated vertex is fine (and stays isolated).
  const auto ok = detail::build_in_bulk(m, result_of({{0, 1, 2}, {0, 2, 3}}));
  REQUIRE(ok);
  CHECK(ok->is_isolated(TriMesh::VertexHandle(6)));
  check_links(*ok);
}
