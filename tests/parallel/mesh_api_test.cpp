// The embedding API: progress, cancellation, several host threads at once; the two
// stages of mesh() on subsets of patches (what a front-end that spreads patches over
// processes does).
#include <catch2/catch.hpp>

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
  const MeshResult r = mesh(m, o);
  REQUIRE(seen.size() == m.patches.size());
  for (std::size_t i = 0; i < seen.size(); ++i) {
    CHECK(seen[i].patches_done == i + 1);
    CHECK(seen[i].n_patches == m.patches.size());
    if (i > 0) CHECK(seen[i].fraction >= seen[i - 1].fraction);
  }
  CHECK(seen.back().fraction == Approx(1.0));
  CHECK(validate(m, r).ok());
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
