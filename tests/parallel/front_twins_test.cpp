// The fronts' adjacency handed over to the half-edges (issue 16, items 1 and 2):
// mesh_plane() and mesh_surface() give every triangle side's twin as the front
// knew it, exactly the one a search over the triangles finds (none only on loop
// and constraint sides); patch_topology() built from those twins (cut pieces,
// the surface join's repaired ring and reversed loops included) equals the one
// built by the search, field by field; and twins that lie about the faces (a pair
// that is no edge both ways, an edge used twice one way with its twins
// consistent) make it refuse the faces as the search does.
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <set>
#include <utility>
#include <vector>

#include <tbb/task_arena.h>

#include <sdmesh/generate.h>
#include <sdmesh/mesh.h>

#include "core/plane_mesher.h"
#include "core/surface_mesher.h"
#include "generate/hard_clouds.h"
#include "generate/splitmix.h"
#include "parallel/half_edges.h"
#include "parallel/mesh_patch.h"
#include "patches/plane_domain.h"
#include "patches/surface_domain.h"
#include "test_models.h"

using namespace sdmesh;
using Triangles = std::vector<std::array<std::uint32_t, 3>>;

namespace {

constexpr std::uint32_t kNo = detail::kNoTwin;

// A w x w square (three points a side), with `crack` a crack (an embedded chain
// with both ends inside), and a jittered grid of interior points kept off it.
Model square_domain(int grid, std::uint64_t seed, bool with_crack) {
  Model m;
  const double w = 4;
  std::vector<Point3> boundary;
  for (int side = 0; side < 4; ++side)
    for (int k = 0; k < 3; ++k) {
      const double t = k * w / 3;
      boundary.push_back(side == 0 ? Point3{t, 0, 0} : side == 1 ? Point3{w, t, 0} : side == 2 ? Point3{w - t, w, 0}
                                                                                              : Point3{0, w - t, 0});
    }
  test::add_curve(m, boundary, /*closed=*/true);
  Patch patch;
  patch.loops.push_back(Loop{{CurveRef{0, false}}});
  const std::vector<Point3> crack = {{1, 1, 0}, {2, 1.7, 0}, {3, 1.2, 0}, {3.1, 3, 0}};
  if (with_crack) patch.embedded.push_back(test::add_curve(m, crack, /*closed=*/false));
  m.patches.push_back(patch);
  test::add_jittered_grid(m, w, grid, seed, with_crack ? std::vector<std::vector<Point3>>{crack}
                                                      : std::vector<std::vector<Point3>>{},
                          0.2 * w / grid);
  return m;
}

std::uint64_t key(std::uint32_t a, std::uint32_t b) { return std::uint64_t{a} << 32 | b; }

// Per slot 3 f + k, the slot running the same edge the other way (kNo: none), by search.
std::vector<std::uint32_t> searched_twins(const Triangles& tris) {
  std::map<std::uint64_t, std::uint32_t> slot_of;
  for (std::uint32_t f = 0; f < tris.size(); ++f)
    for (std::uint32_t k = 0; k < 3; ++k) slot_of[key(tris[f][k], tris[f][(k + 1) % 3])] = 3 * f + k;
  std::vector<std::uint32_t> twin(3 * tris.size(), kNo);
  for (std::uint32_t f = 0; f < tris.size(); ++f)
    for (std::uint32_t k = 0; k < 3; ++k) {
      const auto it = slot_of.find(key(tris[f][(k + 1) % 3], tris[f][k]));
      if (it != slot_of.end()) twin[3 * f + k] = it->second;
    }
  return twin;
}

void require_same(const detail::PatchTopology& a, const detail::PatchTopology& b);

// Patch p meshed by mesh_patch() on `threads` threads, cut where it has split_points
// points: its half-edges (from the front's twins) equal those the search finds.
void require_topology_as_searched(const Model& m, const detail::PreparedModel& prepared, std::size_t p,
                                  std::size_t split_points, int threads) {
  Options options;
  options.split_points = split_points;
  detail::PatchMesh slot;
  tbb::task_arena(threads).execute([&] { detail::mesh_patch(prepared, p, options, slot); });
  REQUIRE_FALSE(slot.error);
  REQUIRE(slot.topology.ok);
  // The same faces in the patch's local indices, their twins searched.
  std::map<std::uint32_t, std::uint32_t> local_of;
  for (std::uint32_t v = 0; v < slot.topology.global.size(); ++v) local_of[slot.topology.global[v]] = v;
  Triangles local = slot.triangles;
  for (auto& t : local)
    for (auto& v : t) v = local_of.at(v);
  require_same(slot.topology, detail::patch_topology(local, slot.topology.global, m.points));
}

void require_same(const detail::PatchTopology& a, const detail::PatchTopology& b) {
  REQUIRE(a.ok == b.ok);
  if (!a.ok) return;
  CHECK(a.global == b.global);
  CHECK(a.slot == b.slot);
  CHECK(a.boundary == b.boundary);
  CHECK(a.first_slot == b.first_slot);
  CHECK(a.degree == b.degree);
  CHECK(a.open == b.open);
  CHECK(a.n_edges == b.n_edges);
}

std::vector<Point3> some_points(std::size_t n) {
  std::vector<Point3> p(n);
  for (std::size_t i = 0; i < n; ++i) p[i] = {static_cast<double>(i), static_cast<double>(i * i % 7), 0};
  return p;
}

}  // namespace

TEST_CASE("the plane front hands over every twin a search finds", "[front][twins]") {
  std::vector<Model> models;
  for (std::uint64_t seed : {1, 2, 3}) models.push_back(generate_plane_holes(0.03, seed));
  models.push_back(generate_square_lattice(30, 0.1));  // co-circular everywhere
  for (std::uint64_t seed : {4, 5}) models.push_back(test::random_domain(seed, 400, 0));
  models.push_back(square_domain(25, 6, true));
  for (const Model& m : models) {
    const detail::PlaneProblem problem = detail::make_plane_patch(detail::prepare_model(m), 0).problem;
    std::vector<std::uint32_t> twins;
    const Triangles tris = detail::mesh_plane(problem, nullptr, nullptr, nullptr, &twins);
    REQUIRE(twins.size() == 3 * tris.size());
    // The sides the front cannot know: loop and constraint segments, either way.
    std::set<std::uint64_t> fixed;
    for (const auto& loop : problem.loops)
      for (std::size_t i = 0; i < loop.size(); ++i) {
        fixed.insert(key(loop[i], loop[(i + 1) % loop.size()]));
        fixed.insert(key(loop[(i + 1) % loop.size()], loop[i]));
      }
    for (const auto& c : problem.constraints) fixed.insert(key(c[0], c[1])), fixed.insert(key(c[1], c[0]));
    const std::vector<std::uint32_t> searched = searched_twins(tris);
    std::size_t known = 0, on_constraints = 0;
    for (std::uint32_t s = 0; s < twins.size(); ++s) {
      const auto& t = tris[s / 3];
      const bool is_fixed = fixed.count(key(t[s % 3], t[(s % 3 + 1) % 3])) > 0;
      if (twins[s] != kNo) {
        ++known;
        REQUIRE(twins[s] == searched[s]);
        REQUIRE_FALSE(is_fixed);
      } else {
        REQUIRE(is_fixed);
        on_constraints += searched[s] != kNo;
      }
    }
    CHECK(known > 0);
    CHECK(on_constraints == 2 * problem.constraints.size());  // both sides of each constraint
  }
}

TEST_CASE("the surface front hands over every twin a search finds where its triangles stand", "[front][twins]") {
  for (const Model& m : {generate_sphere_cap(0.05), generate_torus(0.2), generate_cylinder_sphere(0.1)}) {
    const detail::PreparedModel prepared = detail::prepare_model(m);
    for (std::size_t p = 0; p < m.patches.size(); ++p) {
      const detail::SurfaceProblem problem = detail::make_surface_patch(prepared, p).problem;
      std::vector<std::uint32_t> twins = {1, 2, 3};  // replaced
      detail::SurfaceStats stats;
      const Triangles tris = detail::mesh_surface(problem, &stats, nullptr, nullptr, &twins);
      REQUIRE(stats.n_flips == 0);
      REQUIRE(stats.n_recovered_regions == 0);
      REQUIRE(twins.size() == 3 * tris.size());
      std::set<std::uint64_t> loop_sides;
      for (const auto& loop : problem.loops)
        for (std::size_t i = 0; i < loop.size(); ++i) loop_sides.insert(key(loop[i], loop[(i + 1) % loop.size()]));
      const std::vector<std::uint32_t> searched = searched_twins(tris);
      for (std::uint32_t s = 0; s < twins.size(); ++s) {
        const auto& t = tris[s / 3];
        if (loop_sides.count(key(t[s % 3], t[(s % 3 + 1) % 3]))) {
          REQUIRE(twins[s] == kNo);
          REQUIRE(searched[s] == kNo);
        } else {
          REQUIRE(twins[s] == searched[s]);
          REQUIRE(twins[s] != kNo);
        }
      }
    }
  }
}

TEST_CASE("patch_topology from the front's twins equals the search's, cut pieces and reversed loops included",
          "[front][twins][parallel]") {
  const Model holes = generate_plane_holes(0.012, 7);  // about 7000 points
  Model reversed = square_domain(70, 8, false);        // loops clockwise: the patch faces -z
  test::reverse_loops(reversed, 0);
  Model crack = square_domain(40, 9, true);
  test::reverse_loops(crack, 0);
  for (const Model* m : std::vector<const Model*>{&holes, &reversed, &crack}) {
    const detail::PreparedModel prepared = detail::prepare_model(*m);
    REQUIRE(detail::make_plane_patch(prepared, 0).reversed == (m != &holes));
    // Cut into pieces, the pieces again (not the crack's domain: constraints are not cut).
    for (int threads : {1, 2}) require_topology_as_searched(*m, prepared, 0, 900, threads);
  }
  // Surface patches cut into pieces, joined and repaired along the cut; with noise
  // off the surface the repair passes (inside the pieces and along each corridor)
  // flip faces, and the half-edges must still be those a search finds.
  std::size_t flips = 0;
  for (const Model& m : {generate_sphere_cap(0.03), generate_torus(0.12),
                         detail::noisy_paper_surface("sphere-cap", 0.03, 0.5, 0.3, 3),
                         detail::noisy_paper_surface("torus", 0.12, 0.5, 0.3, 5)}) {
    const detail::PreparedModel prepared = detail::prepare_model(m);
    for (std::size_t p = 0; p < m.patches.size(); ++p)
      for (int threads : {1, 2}) require_topology_as_searched(m, prepared, p, 300, threads);
    Options options;
    options.split_points = 300;
    for (const PatchReport& r : mesh(m, options).patches) flips += r.n_repair_flips;
  }
  CHECK(flips > 0);
}

TEST_CASE("patch_topology refuses front twins that lie about the faces", "[front][twins]") {
  const std::vector<Point3> points = some_points(8);
  std::vector<std::uint32_t> global(8);
  for (std::uint32_t v = 0; v < 8; ++v) global[v] = v;
  // A fan of four faces round vertex 0, closed: its twins, then a pair broken.
  const Triangles fan = {{0, 1, 2}, {0, 2, 3}, {0, 3, 4}, {0, 4, 1}};
  std::vector<std::uint32_t> twins = searched_twins(fan);
  require_same(detail::patch_topology(fan, global, points, twins), detail::patch_topology(fan, global, points));
  REQUIRE(detail::patch_topology(fan, global, points, twins).ok);
  std::vector<std::uint32_t> swapped = twins;  // 0 -> 1 paired with 0 -> 2's twin: no edge both ways
  std::swap(swapped[0], swapped[3]);
  swapped[swapped[0]] = 0, swapped[swapped[3]] = 3;
  CHECK_FALSE(detail::patch_topology(fan, global, points, swapped).ok);
  std::vector<std::uint32_t> one_sided = twins;  // a twin whose own twin is another slot
  one_sided[0] = 1;
  CHECK_FALSE(detail::patch_topology(fan, global, points, one_sided).ok);
  std::vector<std::uint32_t> out_of_range = twins;
  out_of_range[0] = 99;
  CHECK_FALSE(detail::patch_topology(fan, global, points, out_of_range).ok);
  // Edge 0 -> 1 twice and 1 -> 0 twice, each pair's twins consistent: two faces
  // each side (closed round vertex 0, link 1 2 1 3), and two open diamonds.
  const Triangles pillow = {{0, 1, 2}, {0, 2, 1}, {0, 1, 3}, {0, 3, 1}};
  std::vector<std::uint32_t> p(12, kNo);
  auto pair = [&](std::uint32_t a, std::uint32_t b) { p[a] = b, p[b] = a; };
  pair(2, 3);   // 2 -> 0 | 0 -> 2
  pair(5, 6);   // 1 -> 0 | 0 -> 1 (face 2)
  pair(8, 9);   // 3 -> 0 | 0 -> 3
  pair(11, 0);  // 1 -> 0 | 0 -> 1 (face 0)
  pair(1, 4);   // 1 -> 2 | 2 -> 1
  pair(7, 10);  // 1 -> 3 | 3 -> 1
  CHECK_FALSE(detail::patch_topology(pillow, global, points).ok);
  CHECK_FALSE(detail::patch_topology(pillow, global, points, p).ok);
  const Triangles diamonds = {{0, 1, 2}, {1, 0, 3}, {0, 1, 5}, {1, 0, 6}};
  std::vector<std::uint32_t> d(12, kNo);
  d[0] = 3, d[3] = 0, d[6] = 9, d[9] = 6;
  CHECK_FALSE(detail::patch_topology(diamonds, global, points).ok);
  CHECK_FALSE(detail::patch_topology(diamonds, global, points, d).ok);
  // An unpaired side twice one way (both left to the pairing by ends).
  const Triangles twice = {{0, 1, 2}, {0, 1, 3}};
  std::vector<std::uint32_t> none(6, kNo);
  CHECK_FALSE(detail::patch_topology(twice, global, points, none).ok);
  // Unpaired sides are paired by their ends: the fan with no twins at all.
  std::vector<std::uint32_t> unknown(12, kNo);
  require_same(detail::patch_topology(fan, global, points, unknown), detail::patch_topology(fan, global, points));
}

TEST_CASE("patch_topology's parallel passes give what its serial ones give, for patches big enough to split",
          "[front][twins][parallel]") {
  // Over 4 * 2^14 faces a patch alone on the critical path takes the parallel
  // passes, one beside other patches the serial ones (alone = false).
  const Model holes = generate_plane_holes(0.005, 4);  // about 39 000 points, 78 000 faces
  const Model cap = generate_sphere_cap(sphere_cap_rho_for_triangles(2.4e5));  // 3 patches of 80 000 faces
  for (const Model* m : {&holes, &cap}) {
    const detail::PreparedModel prepared = detail::prepare_model(*m);
    for (std::size_t p = 0; p < m->patches.size(); ++p) {
      detail::PatchMesh slot;
      tbb::task_arena(2).execute([&] { detail::mesh_patch(prepared, p, Options{}, slot); });
      REQUIRE_FALSE(slot.error);
      REQUIRE(slot.triangles.size() > 4 * (std::size_t{1} << 14));
      std::map<std::uint32_t, std::uint32_t> local_of;
      for (std::uint32_t v = 0; v < slot.topology.global.size(); ++v) local_of[slot.topology.global[v]] = v;
      Triangles local = slot.triangles;
      for (auto& t : local)
        for (auto& v : t) v = local_of.at(v);
      detail::PatchTopology split, serial;
      tbb::task_arena(2).execute([&] {
        split = detail::patch_topology(local, slot.topology.global, m->points, {}, /*alone=*/true);
        serial = detail::patch_topology(local, slot.topology.global, m->points, {}, /*alone=*/false);
      });
      REQUIRE(split.ok);
      require_same(split, serial);
      require_same(slot.topology, serial);  // and the front's twins, checked, give the same
    }
  }
}
