// One big plane patch in parallel (issue 16, item 4): the domain cut along the
// corridor of its constrained Delaunay triangles that cross a line
// (core/patch_split.h). In general position the corridor and Algorithm 2 on each
// piece give exactly the whole front's triangles; on lattices (co-circular
// everywhere) a Delaunay triangulation still, every point a vertex, the Euler
// count kept; and through mesh() a big patch gives the same bytes at any thread
// count.
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <set>
#include <string>
#include <vector>

#include <sdmesh/generate.h>
#include <sdmesh/mesh.h>
#include <sdmesh/validate.h>

#include "check/quality.h"
#include "core/edge_map.h"
#include "test_models.h"
#include "generate/hard_clouds.h"
#include "core/patch_split.h"
#include "core/surface_checks.h"
#include "core/surface_mesher.h"
#include "patches/plane_domain.h"
#include "patches/surface_domain.h"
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
  return detail::join_pieces(split, {detail::mesh_plane(split.pieces[0]), detail::mesh_plane(split.pieces[1])});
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

// m meshed as o says on one thread: certified (Delaunay in the plane, Definition 4
// d) on a surface), every point a vertex; then the same bytes on 2 and 4 threads.
MeshResult require_same_at_any_threads(const Model& m, Options o) {
  o.threads = 1;
  const MeshResult one = mesh(m, o);
  const ValidationReport v = validate(m, one);
  CHECK(v.ok());
  CHECK(v.n_lost_points == 0);
  CHECK(v.n_delaunay_violations == 0);
  for (int threads : {2, 4}) {
    o.threads = threads;
    CHECK(mesh(m, o).triangles == one.triangles);
  }
  return one;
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

TEST_CASE("a plane patch big enough to be cut gives the same bytes at 1, 2 and 4 threads", "[plane][split][parallel]") {
  const Model m = generate_plane_holes(0.006, 2);  // about 2.7e4 points: cut twice, then its pieces
  Options o;
  o.split_points = 6000;
  const MeshResult one = require_same_at_any_threads(m, o);
  // In general position the cut changes nothing but the order of the triangles.
  Options whole = o;
  whole.split_points = 0;
  CHECK(canonical(mesh(m, whole).triangles) == canonical(one.triangles));
}

TEST_CASE("a surface patch cut along its corridor: the pieces and the corridor make a sound semi-Delaunay mesh",
          "[surface][split]") {
  // Each sector of a sphere cap, and a torus patch, cut once: Algorithm 3 on each
  // piece, the corridor from the walk, the repair pass over the corridor's edges;
  // then what a patch's mesh must be (every point a vertex, one fan per point,
  // loops kept) and Definition 4 d) across every interior edge.
  for (const Model& m : {generate_sphere_cap(0.02), generate_sphere_cap(0.008), generate_torus(0.05)}) {
    const detail::PreparedModel prepared = detail::prepare_model(m);
    for (std::size_t p = 0; p < std::min<std::size_t>(m.patches.size(), 3); ++p) {
      INFO("patch " << p << " of " << m.patches.size() << ", " << m.n_points() << " points");
      const detail::SurfaceProblem pr = detail::make_surface_patch(prepared, p).problem;
      detail::SurfaceSplit split;
      REQUIRE(detail::split_surface(pr, split));
      CHECK(split.pieces[0].points.size() > pr.points.size() / 4);
      CHECK(split.pieces[1].points.size() > pr.points.size() / 4);
      const std::array<Triangles, 2> pieces{detail::mesh_surface(split.pieces[0]), detail::mesh_surface(split.pieces[1])};
      Triangles cut;
      std::size_t flips = 0;
      CHECK(detail::join_surface_pieces(pr, split, pieces, cut, flips));
      CHECK(detail::unsound(pr, cut) == "");
      CHECK(detail::count_d_violations(pr, cut) == 0);
    }
  }
}

TEST_CASE("a surface patch big enough to be cut gives the same bytes at 1, 2 and 4 threads", "[surface][split][parallel]") {
  for (const Model& m : {generate_sphere_cap(0.01), generate_torus(0.04)}) {
    Options o;
    o.split_points = 1500;  // every sector or torus patch cut, and its pieces again
    require_same_at_any_threads(m, o);
  }
}

TEST_CASE("noisy surface patches cut and cut again: mended in place near every corridor, certified, the same "
          "bytes at 1, 2 and 4 threads", "[surface][split][parallel]") {
  // Noise off the surface (half a spacing, and 0.3 along it) leaves faces near a
  // corridor that break Definition 4 d): the repair pass flips them inside the
  // pieces' own lists, at every level of the cut. The whole must still be the
  // certificate's semi-Delaunay mesh with every point a vertex.
  std::size_t flips = 0;
  for (const char* shape : {"torus", "sphere-cap"}) {
    for (std::uint64_t seed = 1; seed <= 4; ++seed) {
      const Model m = detail::noisy_paper_surface(shape, std::string(shape) == "torus" ? 0.05 : 0.012, 0.5, 0.3, seed);
      CAPTURE(shape, seed, m.n_points());
      Options o;
      o.split_points = 1000;
      for (const PatchReport& r : require_same_at_any_threads(m, o).patches) flips += r.n_repair_flips;
    }
  }
  CHECK(flips > 0);
}

TEST_CASE("hard clouds cut into small pieces stay valid: noisy, curved, anisotropic, graded", "[surface][split][robust]") {
  // split_points far below the patch sizes cuts every patch of these clouds (where a
  // cut exists), and the pieces again: whatever the cut gives must pass the
  // certificate, since a cut that breaks d) falls back to the whole patch.
  std::vector<Model> clouds;
  for (std::uint64_t seed = 1; seed <= 2; ++seed) {
    clouds.push_back(detail::noisy_paper_surface("torus", 0.08, 0.4, 0.3, seed));
    clouds.push_back(detail::noisy_paper_surface("sphere-cap", 0.03, 0.5, 0.3, seed));
    clouds.push_back(detail::noisy_paper_surface("cylinder-cuboid", 0.06, 0.3, 0.2, seed));
    clouds.push_back(detail::height_field(60, 12, 0.3, seed));
    clouds.push_back(detail::saddle(0.02, 60, 1.0, 0.3, seed));
    clouds.push_back(detail::anisotropic_sheet(8, 0.3, seed));
    clouds.push_back(detail::graded_sheet(20, seed));
  }
  std::size_t n_cut = 0;
  for (std::size_t i = 0; i < clouds.size(); ++i) {
    INFO("cloud " << i);
    Options o;
    o.split_points = 0;
    const auto whole = canonical(mesh(clouds[i], o).triangles);
    o.split_points = 400;
    o.threads = 2;
    const MeshResult r = mesh(clouds[i], o);
    const ValidationReport v = validate(clouds[i], r);
    CAPTURE(v.messages.empty() ? std::string() : v.messages.front());
    CHECK(v.ok());
    CHECK(v.n_lost_points == 0);
    o.threads = 1;
    CHECK(mesh(clouds[i], o).triangles == r.triangles);
    n_cut += canonical(r.triangles) != whole;  // a cut kept (not fallen back to the whole patch)
  }
  CHECK(n_cut >= clouds.size() / 2);
}

TEST_CASE("plane domains cut into small pieces stay constrained Delaunay: holes, lattices, hexagons", "[plane][split]") {
  std::vector<Model> domains;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) domains.push_back(generate_plane_holes(0.02, seed));
  domains.push_back(generate_square_lattice(40, 1.0));
  domains.push_back(generate_square_lattice(25, 0.001));
  domains.push_back(generate_hex_lattice(25, 1.0));
  for (std::size_t i = 0; i < domains.size(); ++i) {
    INFO("domain " << i);
    Options o;
    o.split_points = 300;
    o.threads = 2;
    const MeshResult r = mesh(domains[i], o);
    const ValidationReport v = validate(domains[i], r);
    CHECK(v.ok());
    CHECK(v.n_delaunay_violations == 0);
    CHECK(v.n_lost_points == 0);
    o.threads = 1;
    CHECK(mesh(domains[i], o).triangles == r.triangles);
  }
}

TEST_CASE("Ranks::kth_smallest, the cut's median, equals std::nth_element's value", "[plane][split]") {
  sdmesh::test::Rng rng(71);
  auto check = [](std::vector<double> values, const std::string& what) {
    CAPTURE(what, values.size());
    std::vector<double> sorted = values;
    std::sort(sorted.begin(), sorted.end());
    for (std::size_t k : {std::size_t{0}, values.size() / 3, values.size() / 2, values.size() - 1}) {
      CAPTURE(k);
      CHECK(detail::Ranks(values).kth_smallest(k) == sorted[k]);
    }
  };
  std::vector<double> uniform, clustered, repeated, wide, tiny, constant(500, 2.5);
  for (int i = 0; i < 100000; ++i) uniform.push_back(rng.uniform(-1, 1));
  // Nearly all in one bucket: the selection then runs on almost everything.
  for (int i = 0; i < 20000; ++i) clustered.push_back(i % 1000 == 0 ? rng.uniform(-1e6, 1e6) : 1 + 1e-12 * rng.uniform(0, 1));
  for (int i = 0; i < 30000; ++i) repeated.push_back(static_cast<double>(i % 7));  // ties across the median
  for (int i = 0; i < 5000; ++i) wide.push_back(rng.uniform(-1, 1) * 1.5e308);  // hi - lo overflows
  for (int i = 0; i < 5000; ++i) tiny.push_back(rng.uniform(0, 1) * 1e-310);    // 4096 / range overflows
  check(uniform, "uniform");
  check(clustered, "clustered");
  check(repeated, "repeated");
  check(wide, "wide");
  check(tiny, "tiny");
  check(constant, "constant");
  check({3.0}, "one value");
}
