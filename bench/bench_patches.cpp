// Patches in parallel (issue 4's targets): mesh() end to end of the meshing stage
// (all patches, orientation and the stitched OpenMesh mesh) at 1 and 2 threads.
//  - BM_balanced/T/S: the torus, 8 equal patches, about 10^6 points, T threads,
//    S = 1 with the stitched OpenMesh mesh, 0 without (Options::stitch): the
//    time of /T/1 less that of /T/0 is what stitching costs, as far as this noisy
//    machine lets two runs compare; stitch_share measures it inside one run.
//  - BM_dominant: one flat patch holding half (or 80%) of the points, placed LAST
//    in patch order, beside the 8 torus patches: largest-first scheduling starts
//    it at once, so 2 threads take max(T_big, T/2).
// Counters: tri_per_s, stitch_share (stitching's part of the time: the assembly's
// seconds_stitch plus the patches' own PatchReport::seconds_stitch spread over the
// threads, all measured inside the run), peak RSS per million triangles. Quote the
// medians, and ratios measured in one run.
#include <benchmark/benchmark.h>

#include "bench/bench_counters.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include <sdmesh/generate.h>
#include <sdmesh/mesh.h>
#include <sdmesh/model.h>

namespace {

using sdmesh::bench::peak_rss_mb;

// b appended to a (indices shifted), moved by dz so that the bodies are apart.
sdmesh::Model concatenate(sdmesh::Model a, const sdmesh::Model& b, double dz) {
  const auto np = static_cast<std::uint32_t>(a.points.size());
  const auto nc = static_cast<std::uint32_t>(a.curves.size());
  const auto npatch = static_cast<int>(a.patches.size());
  for (std::size_t i = 0; i < b.points.size(); ++i) {
    a.points.push_back({b.points[i].x, b.points[i].y, b.points[i].z + dz});
    a.owner.push_back(b.owner[i] < 0 ? -1 : b.owner[i] + npatch);
  }
  for (sdmesh::Curve c : b.curves) {
    for (auto& v : c.points) v += np;
    a.curves.push_back(std::move(c));
  }
  for (sdmesh::Patch p : b.patches) {
    for (auto& loop : p.loops)
      for (auto& r : loop.curves) r.curve += nc;
    a.patches.push_back(std::move(p));
  }
  a.source = {};
  return a;
}

sdmesh::Model torus(double n_points) { return sdmesh::generate_torus(std::sqrt(79.7 / n_points)); }

void run(benchmark::State& state, const sdmesh::Model& model) {
  sdmesh::Options options;
  options.threads = static_cast<int>(state.range(0));
  options.validate = false;
  options.stitch = state.range(1) != 0;
  std::size_t n_tri = 0;
  double stitch = 0, total = 0;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    sdmesh::MeshResult r = sdmesh::mesh(model, options);
    total += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    // The assembly, plus the patches' own half-edges spread over the threads.
    double in_patches = 0;
    for (const auto& p : r.patches) in_patches += p.seconds_stitch;
    stitch += r.seconds_stitch + in_patches / std::min<double>(options.threads, r.patches.size());
    n_tri = r.triangles.size();
    benchmark::DoNotOptimize(r.mesh.get());
  }
  state.counters["points"] = static_cast<double>(model.n_points());
  state.counters["patches"] = static_cast<double>(model.patches.size());
  state.counters["tri_per_s"] =
      benchmark::Counter(static_cast<double>(n_tri), benchmark::Counter::kIsIterationInvariantRate);
  state.counters["stitch_share"] = total > 0 ? stitch / total : 0;
  state.counters["peak_MB_per_Mtri"] = peak_rss_mb() / (static_cast<double>(n_tri) / 1e6);
}

void BM_balanced(benchmark::State& state) {
  static const sdmesh::Model model = torus(1e6);
  run(state, model);
}

// The flat patch: generate_plane_holes' 7-gon with holes, about 0.985 / rho^2 points.
void BM_dominant_half(benchmark::State& state) {
  static const sdmesh::Model model =
      concatenate(torus(5e5), sdmesh::generate_plane_holes(std::sqrt(0.985 / 5e5), 1), 10);
  run(state, model);
}

void BM_dominant_80(benchmark::State& state) {
  static const sdmesh::Model model =
      concatenate(torus(2e5), sdmesh::generate_plane_holes(std::sqrt(0.985 / 8e5), 1), 10);
  run(state, model);
}

}  // namespace

BENCHMARK(BM_balanced)
    ->Args({1, 1})
    ->Args({2, 1})
    ->Args({1, 0})
    ->Args({2, 0})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(1);
BENCHMARK(BM_dominant_half)->Args({1, 1})->Args({2, 1})->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);
BENCHMARK(BM_dominant_80)->Args({1, 1})->Args({2, 1})->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);
BENCHMARK_MAIN();
