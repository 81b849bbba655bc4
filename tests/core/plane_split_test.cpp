// One big plane patch in parallel (issue 16, item 4): the domain cut along the
// corridor of its constrained Delaunay triangles that cross a line
// (core/plane_split.h). In general position the corridor and Algorithm 2 on each
// piece give exactly the whole front's triangles; on lattices (co-circular
// everywhere) a Delaunay triangulation still, every point a vertex, the Euler
// count kept; and through mesh() a big patch gives the same bytes at any thread
// count.
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <set>
#include <vector>

#include <sdmesh/generate.h>
#include <sdmesh/mesh.h>
#include <sdmesh/validate.h>

#include "check/quality.h"
#include "core/plane_split.h"
#include "patches/plane_domain.h"
#include "patches/prepared_model.h"

using namespace sdmesh;
using detail::PlaneProblem;
using Triangles = std::vector<std::array<std::uint32_t, 3>>;

namespace {

std::set<std::array<std::uint32_t, 3>> canonical(const Triangles& tris) {
  std::set<std::array<std::uint32_t, 3>> s;
  for (auto t : tris) {
    std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
    s.insert(t);
  }
  return s;
}

// The corridor and each piece meshed by Algorithm 2, in the problem's indices.
Triangles mesh_split(const detail::PlaneSplit& split) {
  Triangles out = split.corridor;
  for (int k = 0; k < 2; ++k)
    for (const auto& t : detail::mesh_plane(split.pieces[k]))
      out.push_back({split.global[k][t[0]], split.global[k][t[1]], split.global[k][t[2]]});
  return out;
}

PlaneProblem problem_of(const Model& m) {
  const detail::PreparedModel prepared = detail::prepare_model(m);
  return detail::make_plane_patch(prepared, 0).problem;
}

std::size_t n_loop_points(const PlaneProblem& pr) {
  std::size_t n = 0;
  for (const auto& l : pr.loops) n += l.size();
  return n;
}

}  // namespace

TEST_CASE("a plane domain cut along its corridor meshes to the whole front's triangles", "[plane][split]") {
  for (double rho : {0.03, 0.01, 0.004})
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      INFO("rho " << rho << ", seed " << seed);
      const PlaneProblem pr = problem_of(generate_plane_holes(rho, seed));
      detail::PlaneSplit split;
      REQUIRE(detail::split_plane(pr, split));
      CHECK(!split.corridor.empty());
      CHECK(split.pieces[0].points.size() > pr.points.size() / 4);
      CHECK(split.pieces[1].points.size() > pr.points.size() / 4);
      const Triangles cut = mesh_split(split);
      CHECK(cut.size() == detail::mesh_plane(pr).size());
      CHECK(canonical(cut) == canonical(detail::mesh_plane(pr)));
    }
}

TEST_CASE("on lattices (co-circular everywhere) the cut mesh is still Delaunay and loses nothing", "[plane][split]") {
  for (const Model& m : {generate_square_lattice(60, 1.0), generate_hex_lattice(40, 1.0)}) {
    const PlaneProblem pr = problem_of(m);
    detail::PlaneSplit split;
    REQUIRE(detail::split_plane(pr, split));
    const Triangles cut = mesh_split(split);
    // Euler: a polygon with n points, b on its boundary, has 2n - b - 2 triangles.
    CHECK(cut.size() == 2 * pr.points.size() - n_loop_points(pr) - 2);
    std::vector<char> used(pr.points.size(), 0);
    std::set<std::pair<std::uint32_t, std::uint32_t>> directed;
    for (const auto& t : cut)
      for (int k = 0; k < 3; ++k) {
        used[t[k]] = 1;
        CHECK(directed.insert({t[k], t[(k + 1) % 3]}).second);  // each directed edge once
      }
    CHECK(std::count(used.begin(), used.end(), 0) == 0);
    CHECK(detail::count_delaunay_violations(pr.points, cut) == 0);
  }
}

TEST_CASE("a plane patch big enough to be cut gives the same bytes at 1, 2 and 4 threads", "[plane][split][parallel][slow]") {
  const Model m = generate_plane_holes(0.0019, 2);  // about 2.7e5 points: cut once
  REQUIRE(m.n_points() >= (std::size_t{1} << 18));
  Options o;
  o.threads = 1;
  const MeshResult one = mesh(m, o);
  const ValidationReport v = validate(m, one);
  CHECK(v.ok());
  CHECK(v.n_delaunay_violations == 0);
  CHECK(v.n_lost_points == 0);
  for (int threads : {2, 4}) {
    o.threads = threads;
    CHECK(mesh(m, o).triangles == one.triangles);
  }
}
