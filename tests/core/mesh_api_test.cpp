// The embedding API: progress, cancellation, several host threads at once.
#include <catch2/catch.hpp>

#include <atomic>
#include <thread>
#include <vector>

#include <sdmesh/error.h>
#include <sdmesh/generate.h>
#include <sdmesh/mesh.h>
#include <sdmesh/validate.h>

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
