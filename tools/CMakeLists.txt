# Header-only helpers shared by the CLI and the benchmarks (number parsing, fixed
# text, timing, the paper's Table 1); never part of the sdmesh library.
add_library(sdmesh_tools INTERFACE)
target_include_directories(sdmesh_tools INTERFACE ${PROJECT_SOURCE_DIR})
target_compile_features(sdmesh_tools INTERFACE cxx_std_17)
