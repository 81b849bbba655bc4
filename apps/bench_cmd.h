#pragma once
/// `sdmesh bench table1`: the paper's Table 1 (section 6) reproduced on the
/// 3-patch sphere cap, with our mesh-stage and end-to-end medians beside the
/// paper's CPU times, then the same at 10^5, 10^6 and (when asked) 10^7 points.
#include <iosfwd>
#include <string>
#include <vector>

namespace sdmesh::cli {

/// One column of the paper's Table 1: triangles and CPU seconds (dual core Intel
/// 2 x 2.4 GHz, 3 GB RAM).
struct PaperTable1Entry {
  double triangles;
  double seconds;
};

/// The paper's Table 1, as printed.
inline constexpr PaperTable1Entry kPaperTable1[] = {
    {326, 0.006}, {530, 0.007}, {1286, 0.013}, {4963, 0.038}, {7779, 0.051}, {10279, 0.0905}};

/// The help text of `sdmesh bench` (one entry of `sdmesh --help`).
extern const char* const kUsageBench;

/// Runs `sdmesh bench ARGS...` (args without the word "bench"): prints the table
/// to out, messages ("sdmesh: error: ...") to err, and returns the exit code
/// (0 ok, 1 a size off the paper's count by more than 5% or a write failed,
/// 2 bad usage, 3 meshing failed). Catches its own errors.
int run_bench(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

}  // namespace sdmesh::cli
