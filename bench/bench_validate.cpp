// The certificate against the meshing it certifies (issue 16, item 5): validate()
// and mesh() on the 3-patch sphere cap at 10^5 and 10^6 points, both timed in the
// same process, at 1 and 2 threads (a task_arena of that width around each call).
//  - BM_mesh/N/T: sdmesh::mesh() (no per-patch validation, no stitching: the CLI's
//    mesh stage), N points, T threads.
//  - BM_validate/N/T: sdmesh::validate() of that mesh, T threads; counter
//    over_mesh = this median over BM_mesh/N/T's, measured in this run (the CLI's
//    seconds.validate / seconds.mesh; the target is at most 0.5).
// Quote medians: --benchmark_repetitions=5 --benchmark_report_aggregates_only=true.
#include <benchmark/benchmark.h>

#include "bench/bench_counters.h"

#include <algorithm>
#include <chrono>
#include <map>
#include <utility>
#include <vector>

#include <tbb/task_arena.h>

#include <sdmesh/generate.h>
#include <sdmesh/mesh.h>
#include <sdmesh/validate.h>

namespace {

struct Case {
  sdmesh::Model model;
  sdmesh::MeshResult result;
};

const Case& cap(long n_points) {
  static std::map<long, Case> cache;
  auto it = cache.find(n_points);
  if (it == cache.end()) {
    Case c;
    c.model = sdmesh::generate_sphere_cap(sdmesh::sphere_cap_rho_for_triangles(2.0 * static_cast<double>(n_points)));
    sdmesh::Options opt;
    opt.validate = false;
    opt.stitch = false;
    c.result = sdmesh::mesh(c.model, opt);
    it = cache.emplace(n_points, std::move(c)).first;
  }
  return it->second;
}

// Every mesh() time of a (points, threads) pair, for over_mesh.
std::map<std::pair<long, long>, std::vector<double>>& mesh_seconds() {
  static std::map<std::pair<long, long>, std::vector<double>> s;
  return s;
}

double median_of(std::vector<double> v) {
  if (v.empty()) return 0;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

void BM_mesh(benchmark::State& state) {
  const Case& c = cap(state.range(0));
  sdmesh::Options opt;
  opt.threads = static_cast<int>(state.range(1));
  opt.validate = false;
  opt.stitch = false;
  std::size_t n_tri = 0;
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    auto r = sdmesh::mesh(c.model, opt);
    mesh_seconds()[{state.range(0), state.range(1)}].push_back(
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    n_tri = r.triangles.size();
    benchmark::DoNotOptimize(r.triangles.data());
  }
  sdmesh::bench::mesh_counters(state, c.model.n_points(), n_tri);
}

void BM_validate(benchmark::State& state) {
  const Case& c = cap(state.range(0));
  tbb::task_arena arena(static_cast<int>(state.range(1)));
  std::vector<double> seconds;
  bool ok = true;
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    arena.execute([&] { ok = sdmesh::validate(c.model, c.result).ok() && ok; });
    seconds.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  if (!ok) state.SkipWithError("the mesh does not validate");
  sdmesh::bench::mesh_counters(state, c.model.n_points(), c.result.triangles.size());
  const double mesh = median_of(mesh_seconds()[{state.range(0), state.range(1)}]);
  if (mesh > 0) state.counters["over_mesh"] = median_of(seconds) / mesh;
}

// Each size and thread count: mesh first, then validate (over_mesh needs both).
void arguments(benchmark::internal::Benchmark* b) {
  for (long n : {100000L, 1000000L})
    for (long t : {1L, 2L}) b->Args({n, t});
}

}  // namespace

BENCHMARK(BM_mesh)->Apply(arguments)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_validate)->Apply(arguments)->Unit(benchmark::kMillisecond)->UseRealTime();

BENCHMARK_MAIN();
