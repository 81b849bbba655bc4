#pragma once
// Wall-clock timing shared by the CLI (apps/) and the benchmarks (bench/).
// Header-only.
#include <algorithm>
#include <chrono>
#include <vector>

namespace sdmesh::tools {

using Clock = std::chrono::steady_clock;

/// Seconds from start to now.
inline double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

/// The median of v (the mean of the two middle values for an even count); 0 when empty.
inline double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const std::size_t m = v.size() / 2;
  return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

}  // namespace sdmesh::tools
