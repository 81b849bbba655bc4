#pragma once
// The counters the mesher benchmarks report: points, triangles, triangles per
// second of the timed loop, and the process's peak resident memory. Bench-only.
#include <benchmark/benchmark.h>

#include <sys/resource.h>

#include <cstddef>

namespace sdmesh::bench {

/// The process's peak resident set so far, MiB.
inline double peak_rss_mb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss / 1024.0;
}

/// points, triangles (when asked), tri_per_s (n_triangles per iteration) and
/// peak_rss_MB.
inline void mesh_counters(benchmark::State& state, std::size_t n_points, std::size_t n_triangles,
                          bool triangles = true) {
  state.counters["points"] = static_cast<double>(n_points);
  if (triangles) state.counters["triangles"] = static_cast<double>(n_triangles);
  state.counters["tri_per_s"] =
      benchmark::Counter(static_cast<double>(n_triangles), benchmark::Counter::kIsIterationInvariantRate);
  state.counters["peak_rss_MB"] = peak_rss_mb();
}

}  // namespace sdmesh::bench
