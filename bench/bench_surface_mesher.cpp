// Algorithm 3 on the paper's surfaces, 10^3 .. 10^6 points, one thread.
// Counters: triangles per second (mesh stage, all patches one after another)
// and the process's peak RSS.
#include <benchmark/benchmark.h>

#include "bench/bench_counters.h"

#include <cmath>

#include <sdmesh/generate.h>
#include <sdmesh/mesh.h>

#include "core/surface_mesher.h"
#include "patches/surface_domain.h"

namespace {

using sdmesh::bench::peak_rss_mb;

// Times Algorithm 3 alone on every patch of the model, patches prepared beforehand.
void time_mesh_surface(benchmark::State& state, const sdmesh::Model& m) {
  std::vector<sdmesh::detail::SurfacePatch> patches;
  const sdmesh::detail::PreparedModel prepared = sdmesh::detail::prepare_model(m);
  for (std::size_t p = 0; p < m.patches.size(); ++p)
    patches.push_back(sdmesh::detail::make_surface_patch(prepared, p));
  std::size_t n_tri = 0;
  for (auto _ : state) {
    n_tri = 0;
    for (const auto& patch : patches) {
      auto tris = sdmesh::detail::mesh_surface(patch.problem);
      n_tri += tris.size();
      benchmark::DoNotOptimize(tris.data());
    }
  }
  sdmesh::bench::mesh_counters(state, m.n_points(), n_tri);
}

// sphere-cap (3 patches) with about range(0) points (2n triangles).
void BM_sphere_cap(benchmark::State& state) {
  const double n = static_cast<double>(state.range(0));
  time_mesh_surface(state, sdmesh::generate_sphere_cap(sdmesh::sphere_cap_rho_for_triangles(2 * n)));
}

// The model with only every k-th point of each curve kept (its ends too), the
// other curve points gone: loops k times coarser than the points between them.
sdmesh::Model coarse_loops(const sdmesh::Model& m, std::size_t k) {
  std::vector<char> drop(m.n_points(), 0);
  for (const auto& c : m.curves)
    for (std::size_t j = 1; j + 1 < c.points.size(); ++j)
      if (j % k != 0) drop[c.points[j]] = 1;
  std::vector<std::uint32_t> renamed(m.n_points());
  sdmesh::Model out;
  for (std::uint32_t v = 0; v < m.n_points(); ++v) {
    if (drop[v]) continue;
    renamed[v] = static_cast<std::uint32_t>(out.points.size());
    out.points.push_back(m.points[v]);
    out.owner.push_back(m.owner[v]);
  }
  for (const auto& c : m.curves) {
    sdmesh::Curve kept;
    for (std::uint32_t v : c.points)
      if (!drop[v]) kept.points.push_back(renamed[v]);
    out.curves.push_back(kept);
  }
  out.patches = m.patches;
  return out;
}

// sphere-cap as above, its loops 6 times coarser than its points (the point grid's
// cubes then come from the points' spacing, not the loops').
void BM_sphere_cap_coarse_loops(benchmark::State& state) {
  const double n = static_cast<double>(state.range(0));
  time_mesh_surface(state, coarse_loops(sdmesh::generate_sphere_cap(sdmesh::sphere_cap_rho_for_triangles(2 * n)), 6));
}

// torus (8 patches, R 2, r 1) with about range(0) points: about 79.7 / rho^2.
void BM_torus(benchmark::State& state) {
  const double n = static_cast<double>(state.range(0));
  time_mesh_surface(state, sdmesh::generate_torus(std::sqrt(79.7 / n)));
}

}  // namespace

BENCHMARK(BM_sphere_cap)->RangeMultiplier(10)->Range(1000, 1000000)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_sphere_cap_coarse_loops)->RangeMultiplier(10)->Range(100000, 1000000)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_torus)->RangeMultiplier(10)->Range(1000, 1000000)->Unit(benchmark::kMillisecond)->UseRealTime();

BENCHMARK_MAIN();
