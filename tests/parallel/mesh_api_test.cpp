// The embedding API: progress, cancellation, several host threads at once; the two
// stages of mesh() on subsets of patches (what a front-end that spreads patches over
// processes does).
#include <catch2/catch.hpp>

#include <algorithm>
#include <atomic>
#include <thread>
#include <vector>

#include <sdmesh/error.h>
#include <sdmesh/generate.h>
#include <sdmesh/mesh.h>
#include <sdmesh/validate.h>

#include "parallel/mesh_patch.h"
#include "parallel/stitch.h"
#include "patches/prepared_model.h"
#include "trimesh_checks.h"

using namespace sdmesh;

TEST_CASE("progress is reported once per patch and reaches 1", "[api]") {
  const Model m = generate_torus(0.2);  // 8 patches
  std::vector<Progress> seen;
  Options o;
  o.progress = [&](const Progress& p) { seen.push_back(p); };
  o.progress_seconds = 0;  // no polling: exactly one call per patch
  const MeshResult r = mesh(m, o);
  REQUIRE(seen.size() == m.patches.size());
  std::size_t n_points = 0;
  for (const PatchReport& p : r.patches) n_points += p.n_points;
  for (std::size_t i = 0; i < seen.size(); ++i) {
    CHECK(seen[i].patches_done == i + 1);
    CHECK(seen[i].n_patches == m.patches.size());
    CHECK(seen[i].n_points == n_points);
    if (i > 0) CHECK(seen[i].fraction >= seen[i - 1].fraction);
    // A patch whose front met all its points counted whole before it finished.
    if (i > 0) CHECK(seen[i].points_placed >= seen[i - 1].points_placed);
  }
  CHECK(seen.back().fraction == 1.0);
  CHECK(seen.back().points_placed == n_points);
  CHECK(validate(m, r).ok());
}

namespace {

// Every call's fields never go back; the last says everything is done.
void check_progress_sequence(const std::vector<Progress>& seen, std::size_t n_patches) {
  REQUIRE(!seen.empty());
  for (std::size_t i = 1; i < seen.size(); ++i) {
    CAPTURE(i, seen[i - 1].points_placed, seen[i].points_placed);
    CHECK(seen[i].fraction >= seen[i - 1].fraction);
    CHECK(seen[i].points_placed >= seen[i - 1].points_placed);
    CHECK(seen[i].patches_done >= seen[i - 1].patches_done);
    CHECK(seen[i].n_points == seen[0].n_points);
  }
  for (const Progress& p : seen) {
    CHECK(p.points_placed <= p.n_points);
    CHECK(p.fraction == Approx(static_cast<double>(p.points_placed) / static_cast<double>(p.n_points)));
  }
  CHECK(seen.back().patches_done == n_patches);
  CHECK(seen.back().fraction == 1.0);
}

// Options that record every progress call into seen, polled every millisecond.
Options recording_progress(std::vector<Progress>& seen) {
  Options o;
  o.progress_seconds = 0.001;
  o.progress = [&seen](const Progress& p) { seen.push_back(p); };
  return o;
}

// Whether some call came while no patch had finished, with 0 < fraction < 1.
bool moved_inside_a_patch(const std::vector<Progress>& seen) {
  return std::any_of(seen.begin(), seen.end(), [](const Progress& p) {
    return p.patches_done == 0 && p.fraction > 0 && p.fraction < 1 && p.points_placed > 0 &&
           p.points_placed < p.n_points;
  });
}

}  // namespace

TEST_CASE("progress moves inside one big plane patch, and changes nothing", "[api][progress]") {
  // About 2e5 points, one patch, below Options::split_points: one front. Polled every
  // millisecond, the callback must see the points placed while that front advances
  // (it takes far longer than a millisecond: 2e5 points, 4e5 triangles).
  const Model m = generate_plane_holes(0.0022, 1);
  REQUIRE(m.patches.size() == 1);
  REQUIRE(m.n_points() > 150000);
  REQUIRE(m.n_points() < Options{}.split_points);
  for (int threads : {1, 2}) {
    CAPTURE(threads);
    std::vector<Progress> seen;
    Options o = recording_progress(seen);
    o.threads = threads;
    const MeshResult r = mesh(m, o);
    check_progress_sequence(seen, 1);
    CHECK(moved_inside_a_patch(seen));
    CHECK(seen.back().n_points == m.n_points());
    // The counters do not touch the result.
    Options plain;
    plain.threads = threads;
    const MeshResult q = mesh(m, plain);
    CHECK(r.triangles == q.triangles);
  }
}

TEST_CASE("progress moves inside a surface patch and through a cut patch", "[api][progress]") {
  SECTION("sphere cap, one thread: the first patch's front is seen before it ends") {
    const Model m = generate_sphere_cap(sphere_cap_rho_for_triangles(200000));
    std::vector<Progress> seen;
    Options o = recording_progress(seen);
    o.threads = 1;
    const MeshResult r = mesh(m, o);
    check_progress_sequence(seen, m.patches.size());
    CHECK(moved_inside_a_patch(seen));
    CHECK(validate(m, r).ok());
  }
  SECTION("a plane patch cut into pieces (small split_points): the pieces' counters add up, at most n") {
    const Model m = generate_plane_holes(0.004, 1);  // about 6e4 points
    std::vector<Progress> seen;
    Options o = recording_progress(seen);
    o.split_points = 5000;
    const MeshResult r = mesh(m, o);
    check_progress_sequence(seen, 1);
    Options plain;
    plain.split_points = 5000;
    CHECK(mesh(m, plain).triangles == r.triangles);
  }
}

TEST_CASE("a raised cancel flag stops mesh() with Cancelled", "[api]") {
  const Model m = generate_torus(0.2);
  std::atomic<bool> stop{true};
  Options o;
  o.cancel = &stop;
  CHECK_THROWS_AS(mesh(m, o), Cancelled);

  // Raised by the host while the first patch reports: the call still ends in Cancelled.
  std::atomic<bool> later{false};
  Options o2;
  o2.threads = 1;
  o2.cancel = &later;
  o2.progress = [&](const Progress&) { later = true; };
  CHECK_THROWS_AS(mesh(m, o2), Cancelled);
}

TEST_CASE("a cancel flag raised from another thread stops a large run", "[api]") {
  const Model m = generate_plane_holes(0.0015, 1);  // about 4.4e5 points, one patch
  std::atomic<bool> stop{false};
  Options o;
  o.cancel = &stop;
  std::thread host([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    stop = true;
  });
  bool cancelled = false;
  try {
    mesh(m, o);
  } catch (const Cancelled&) {
    cancelled = true;
  }
  host.join();
  // The mesher polls every 256 front steps; a run of this size takes far longer
  // than 20 ms on any machine we know, so it must have seen the flag.
  CHECK(cancelled);
}

TEST_CASE("several host threads may call mesh() at once and get the same results", "[api]") {
  const Model a = generate_torus(0.3), b = generate_plane_holes(0.03, 2);
  const MeshResult ra = mesh(a), rb = mesh(b);
  std::vector<MeshResult> out(4);
  std::vector<std::thread> threads;
  for (int i = 0; i < 4; ++i)
    threads.emplace_back([&, i] { out[i] = mesh(i % 2 ? b : a); });
  for (auto& t : threads) t.join();
  for (int i = 0; i < 4; ++i) CHECK(out[i].triangles == (i % 2 ? rb : ra).triangles);
}

TEST_CASE("patches meshed in disjoint subsets and assembled give mesh()'s result", "[api]") {
  for (const Model& model : {generate_cylinder_cuboid(0.2), generate_torus(0.3)}) {
    Options options;
    options.threads = 2;
    const MeshResult whole = mesh(model, options);
    const detail::PreparedModel prepared = detail::prepare_model(model);
    const std::size_t P = model.patches.size();
    REQUIRE(P >= 2);
    // Odd patches first, then even ones, as two ranks would; each run fills only its own slots.
    std::vector<std::uint32_t> odd, even;
    for (std::uint32_t p = 0; p < P; ++p) (p % 2 ? odd : even).push_back(p);
    std::vector<detail::PatchMesh> a = detail::mesh_patches(prepared, odd, options);
    std::vector<detail::PatchMesh> b = detail::mesh_patches(prepared, even, options);
    REQUIRE(a.size() == P);
    std::vector<detail::PatchMesh> slots(P);
    for (std::uint32_t p = 0; p < P; ++p) {
      CHECK((p % 2 ? b[p] : a[p]).triangles.empty());
      slots[p] = std::move(p % 2 ? a[p] : b[p]);
      REQUIRE(!slots[p].error);
    }
    const MeshResult joined = detail::assemble_patches(prepared, std::move(slots), options);
    CHECK(joined.triangles == whole.triangles);
    CHECK(joined.triangle_patch == whole.triangle_patch);
    CHECK(joined.flipped_patches == whole.flipped_patches);
    REQUIRE(joined.mesh);
    CHECK(joined.mesh->n_faces() == whole.triangles.size());
    CHECK(joined.mesh->n_vertices() == model.n_points());
  }
}
