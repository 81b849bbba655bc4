// The prepared model (patches/prepared_model.h): one pass over the model gives
// what patch_loops(), interior_points() and is_plane() give, and a patch's domain
// built from it holds that patch's points only, each once.
#include <catch2/catch.hpp>

#include <algorithm>
#include <set>

#include <sdmesh/generate.h>
#include <sdmesh/model.h>

#include "patches/plane_domain.h"
#include "patches/prepared_model.h"
#include "patches/surface_domain.h"

using namespace sdmesh;
using namespace sdmesh::detail;

namespace {

// Every patch of m: the prepared loops and interiors against the model's own
// functions, and the surface or plane domain against them.
void check_prepared(const Model& m) {
  const PreparedModel prepared = prepare_model(m);
  REQUIRE(prepared.model == &m);
  REQUIRE(prepared.n_patches() == m.patches.size());
  REQUIRE(prepared.plane == is_plane(m));
  const auto interior = interior_points(m);
  REQUIRE(prepared.interior == interior);
  std::size_t owned = 0;
  for (int o : m.owner) owned += o >= 0;
  REQUIRE(prepared.n_owned == owned);
  for (std::size_t p = 0; p < m.patches.size(); ++p) {
    CAPTURE(p);
    const auto loops = patch_loops(m, p);
    REQUIRE(prepared.loops[p] == loops);
    std::size_t n_loop = 0;
    std::set<std::uint32_t> distinct;
    for (const auto& loop : loops) {
      n_loop += loop.size();
      distinct.insert(loop.begin(), loop.end());
    }
    REQUIRE(prepared.size(p) == n_loop + interior[p].size());
    // The domain: the loop points once each, in the order the loops meet them,
    // then the interior points; nothing of another patch.
    std::vector<std::uint32_t> global;
    std::vector<std::vector<std::uint32_t>> local_loops;
    if (prepared.plane) {
      const PlanePatch patch = make_plane_patch(prepared, p);
      global = patch.global;
      local_loops = patch.problem.loops;
    } else {
      const SurfacePatch patch = make_surface_patch(prepared, p);
      global = patch.global;
      local_loops = patch.problem.loops;
      REQUIRE(patch.problem.points.size() == global.size());
      for (std::size_t i = 0; i < global.size(); ++i) {
        REQUIRE(patch.problem.points[i].x == m.points[global[i]].x);
        REQUIRE(patch.problem.points[i].z == m.points[global[i]].z);
      }
    }
    REQUIRE(global.size() == distinct.size() + interior[p].size());
    REQUIRE(std::set<std::uint32_t>(global.begin(), global.end()).size() == global.size());
    REQUIRE(std::equal(interior[p].begin(), interior[p].end(), global.end() - interior[p].size()));
    REQUIRE(local_loops.size() == loops.size());
    for (std::size_t l = 0; l < loops.size(); ++l) {
      REQUIRE(local_loops[l].size() == loops[l].size());
      for (std::size_t i = 0; i < loops[l].size(); ++i) {
        // A plane patch whose loops run clockwise is held reversed.
        const std::uint32_t g = global[local_loops[l][i]];
        if (!prepared.plane) REQUIRE(g == loops[l][i]);
        else REQUIRE(distinct.count(g) == 1);
      }
    }
  }
}

}  // namespace

TEST_CASE("prepared model: the loops, interiors and domains of multipatch surfaces", "[patches][prepared]") {
  // Every curve of these is a seam run by two patches, or a free boundary.
  check_prepared(generate_torus(0.35));
  check_prepared(generate_cylinder_sphere(0.2));
  check_prepared(generate_cylinder_cuboid(0.2));
  check_prepared(generate_sphere_cap(0.2));
}

TEST_CASE("prepared model: plane domains with holes", "[patches][prepared]") {
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    CAPTURE(seed);
    check_prepared(generate_plane_holes(0.05, seed));
  }
}

TEST_CASE("prepared model: a point repeated on a plane loop is still refused", "[patches][prepared]") {
  // Square 0-1-2-3 with loop 0 1 2 0 3 0 ... : point 0 twice on one loop.
  Model m;
  m.points = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0.2, 0.5, 0}};
  m.owner = {-1, -1, -1, -1, -1};
  m.curves = {{{0, 1, 2, 0}}, {{0, 3, 4, 0}}};
  Patch patch;
  patch.loops = {Loop{{CurveRef{0, false}, CurveRef{1, false}}}};
  m.patches = {patch};
  REQUIRE_NOTHROW(check_model(m));
  const PreparedModel prepared = prepare_model(m);
  REQUIRE_THROWS_WITH(make_plane_patch(prepared, 0), Catch::Contains("occurs twice on the patch's loops"));
}
