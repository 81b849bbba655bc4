// The plane mesher (Algorithm 2) on the plane-holes generator, 10^3 .. 10^6 points.
// Counters: triangles per second (of the timed stage) and the process's peak RSS.
#include <benchmark/benchmark.h>

#include "bench/bench_counters.h"

#include <cmath>
#include <map>

#include <sdmesh/generate.h>
#include <sdmesh/mesh.h>

#include "core/plane_mesher.h"
#include "patches/plane_domain.h"

namespace {

// The generator makes about 0.985 / rho^2 points.
const sdmesh::Model& model_of_size(std::int64_t n) {
  static std::map<std::int64_t, sdmesh::Model> cache;
  auto it = cache.find(n);
  if (it == cache.end())
    it = cache.emplace(n, sdmesh::generate_plane_holes(std::sqrt(0.985 / n), 1)).first;
  return it->second;
}

using sdmesh::bench::peak_rss_mb;

// Times Algorithm 2 alone on a prepared patch (the mesh stage of the targets).
void time_mesh_plane(benchmark::State& state, const sdmesh::Model& m) {
  const auto patch = sdmesh::detail::make_plane_patch(sdmesh::detail::prepare_model(m), 0);
  std::size_t n_tri = 0;
  for (auto _ : state) {
    auto tris = sdmesh::detail::mesh_plane(patch.problem);
    n_tri = tris.size();
    benchmark::DoNotOptimize(tris.data());
  }
  sdmesh::bench::mesh_counters(state, m.n_points(), n_tri);
}

void BM_mesh_plane(benchmark::State& state) { time_mesh_plane(state, model_of_size(state.range(0))); }

// A square lattice of about the same size: every four neighbours co-circular, so
// the singular-case rule and the exact predicates' slow paths run at every step.
void BM_mesh_plane_lattice(benchmark::State& state) {
  const int n = static_cast<int>(std::sqrt(static_cast<double>(state.range(0))));
  time_mesh_plane(state, sdmesh::generate_square_lattice(n, 0.1));
}

// The library call: model checks, the domain's exact geometric checks, meshing,
// assembly (no validation pass).
void BM_mesh_api(benchmark::State& state) {
  const sdmesh::Model& m = model_of_size(state.range(0));
  sdmesh::Options opt;
  opt.threads = 1;
  opt.validate = false;
  std::size_t n_tri = 0;
  for (auto _ : state) {
    auto r = sdmesh::mesh(m, opt);
    n_tri = r.triangles.size();
    benchmark::DoNotOptimize(r.triangles.data());
  }
  sdmesh::bench::mesh_counters(state, m.n_points(), n_tri, /*triangles=*/false);
}

}  // namespace

BENCHMARK(BM_mesh_plane)->RangeMultiplier(10)->Range(1000, 1000000)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_mesh_plane_lattice)->RangeMultiplier(10)->Range(1000, 1000000)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_mesh_api)->RangeMultiplier(10)->Range(1000, 1000000)->Unit(benchmark::kMillisecond)->UseRealTime();

BENCHMARK_MAIN();
