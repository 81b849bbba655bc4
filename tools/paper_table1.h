#pragma once
// The paper's Table 1 (section 6), shared by `sdmesh bench table1` and
// bench/bench_table1.cpp.

namespace sdmesh::tools {

/// One column of the paper's Table 1: triangles and CPU seconds (dual core Intel
/// 2 x 2.4 GHz, 3 GB RAM).
struct PaperTable1Entry {
  double triangles;
  double seconds;
};

/// The paper's Table 1, as printed.
inline constexpr PaperTable1Entry kPaperTable1[] = {
    {326, 0.006}, {530, 0.007}, {1286, 0.013}, {4963, 0.038}, {7779, 0.051}, {10279, 0.0905}};

}  // namespace sdmesh::tools
