// The paper's Table 1 (section 6): the 3-patch sphere cap at 326 .. 10279
// triangles, one thread. BM_table1_mesh times sdmesh::mesh() (no validation);
// BM_table1_end_to_end times read MPC + mesh + stitch + write MSH (scratch files
// on /dev/shm when it exists, else the temporary folder). Counters: triangles, the
// paper's CPU seconds, the ratio paper / ours (shown with a "/s" suffix: it is a
// rate counter) and triangles per second.
// `sdmesh bench table1` prints the same figures as a table.
#include <benchmark/benchmark.h>

#include <unistd.h>

#include <filesystem>
#include <map>
#include <string>

#include <sdmesh/generate.h>
#include <sdmesh/io.h>
#include <sdmesh/mesh.h>
#include <sdmesh/openmesh.h>

#include "tools/paper_table1.h"

namespace {

namespace fs = std::filesystem;

const sdmesh::Model& cap_model(double triangles) {
  static std::map<double, sdmesh::Model> cache;
  auto it = cache.find(triangles);
  if (it == cache.end())
    it = cache.emplace(triangles, sdmesh::generate_sphere_cap(sdmesh::sphere_cap_rho_for_triangles(triangles)))
             .first;
  return it->second;
}

void set_counters(benchmark::State& state, std::size_t n_tri, double paper_s) {
  state.counters["triangles"] = static_cast<double>(n_tri);
  state.counters["paper_s"] = paper_s;
  // benchmark divides kIsIterationInvariantRate counters by the total time of all
  // iterations after multiplying by the iteration count: paper_s / seconds per run.
  state.counters["paper_over_ours"] = benchmark::Counter(paper_s, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["tri_per_s"] =
      benchmark::Counter(static_cast<double>(n_tri), benchmark::Counter::kIsIterationInvariantRate);
}

void BM_table1_mesh(benchmark::State& state) {
  const auto& e = sdmesh::tools::kPaperTable1[state.range(0)];
  const sdmesh::Model& m = cap_model(e.triangles);
  sdmesh::Options opt;
  opt.threads = 1;
  opt.validate = false;
  opt.stitch = false;  // mesh stage: no OpenMesh mesh
  std::size_t n_tri = 0;
  for (auto _ : state) {
    auto r = sdmesh::mesh(m, opt);
    n_tri = r.triangles.size();
    benchmark::DoNotOptimize(r.triangles.data());
  }
  set_counters(state, n_tri, e.seconds);
  state.SetLabel(std::to_string(static_cast<long>(e.triangles)) + " paper triangles");
}

void BM_table1_end_to_end(benchmark::State& state) {
  const auto& e = sdmesh::tools::kPaperTable1[state.range(0)];
  // tmpfs when there is one (as `sdmesh bench table1`): the write stage then times
  // formatting and the atomic rename, not this machine's disk.
  std::error_code shm_ec;
  const fs::path dir = fs::is_directory("/dev/shm", shm_ec) && ::access("/dev/shm", W_OK) == 0
                           ? fs::path("/dev/shm")
                           : fs::temp_directory_path();
  const std::string stem = "sdmesh-bench-table1-" + std::to_string(::getpid()) + "-" + std::to_string(state.range(0));
  const std::string mpc = (dir / (stem + ".mpc")).string();
  const std::string msh = (dir / (stem + ".msh")).string();
  sdmesh::write_mpc(mpc, cap_model(e.triangles));
  sdmesh::Options opt;
  opt.threads = 1;
  opt.validate = false;
  std::size_t n_tri = 0;
  for (auto _ : state) {
    const sdmesh::Model m = sdmesh::read_model(mpc);
    auto r = sdmesh::mesh(m, opt);  // stitched: r.mesh
    sdmesh::write_mesh(msh, m, r);
    n_tri = r.mesh->n_faces();
  }
  std::error_code ec;
  fs::remove(mpc, ec);
  fs::remove(msh, ec);
  set_counters(state, n_tri, e.seconds);
  state.SetLabel(std::to_string(static_cast<long>(e.triangles)) + " paper triangles");
}

}  // namespace

BENCHMARK(BM_table1_mesh)->DenseRange(0, 5)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_table1_end_to_end)->DenseRange(0, 5)->Unit(benchmark::kMillisecond)->UseRealTime();

BENCHMARK_MAIN();
