add_executable(bench_plane_mesher bench_plane_mesher.cpp)
target_link_libraries(bench_plane_mesher PRIVATE sdmesh::sdmesh benchmark::benchmark sdmesh_warnings)
target_include_directories(bench_plane_mesher PRIVATE ${PROJECT_SOURCE_DIR})

add_executable(bench_surface_mesher bench_surface_mesher.cpp)
target_link_libraries(bench_surface_mesher PRIVATE sdmesh::sdmesh benchmark::benchmark sdmesh_warnings)
target_include_directories(bench_surface_mesher PRIVATE ${PROJECT_SOURCE_DIR})

# The paper's Table 1 (sphere-cap at its six sizes): mesh stage and end to end.
add_executable(bench_table1 bench_table1.cpp)
target_link_libraries(bench_table1 PRIVATE sdmesh::sdmesh sdmesh_tools benchmark::benchmark sdmesh_warnings)
target_include_directories(bench_table1 PRIVATE ${PROJECT_SOURCE_DIR})

# Time, peak memory and thread speed-up from 10^3 to 10^6 (10^7) points; writes
# docs/perf_*.svg. A plain executable: each size runs in a child process.
add_executable(bench_scaling bench_scaling.cpp)
target_link_libraries(bench_scaling PRIVATE sdmesh::sdmesh sdmesh_tools sdmesh_warnings)
target_include_directories(bench_scaling PRIVATE ${PROJECT_SOURCE_DIR})

# Optional: CGAL (header-only, Debian libcgal-dev with GMP and MPFR) as the peer on
# the same points. The default build does not need it.
find_package(CGAL QUIET)
if(CGAL_FOUND)
  add_executable(bench_peers bench_peers.cpp)
  target_link_libraries(bench_peers PRIVATE sdmesh::sdmesh sdmesh_tools CGAL::CGAL sdmesh_warnings)
  target_include_directories(bench_peers PRIVATE ${PROJECT_SOURCE_DIR})
  # One peer run in a fresh process, for bench/cold_peers.py.
  add_executable(bench_peer_once bench_peer_once.cpp)
  target_link_libraries(bench_peer_once PRIVATE sdmesh::sdmesh sdmesh_tools CGAL::CGAL sdmesh_warnings)
  target_include_directories(bench_peer_once PRIVATE ${PROJECT_SOURCE_DIR})
  message(STATUS "bench_peers: CGAL ${CGAL_VERSION} found")
else()
  message(STATUS "bench_peers: CGAL not found, not built")
endif()

# Patches in parallel: balanced and dominant-patch models at 1 and 2 threads,
# stitching included (issue 4's speed-up and stitching-share targets).
add_executable(bench_patches bench_patches.cpp)
target_link_libraries(bench_patches PRIVATE sdmesh::sdmesh benchmark::benchmark sdmesh_warnings)
target_include_directories(bench_patches PRIVATE ${PROJECT_SOURCE_DIR})

# Issue 11's robustness sweep: success rate of mesh() + validate() against noise,
# curvature and spacing ratios over seeds (a table, not a timing benchmark).
add_executable(bench_robustness bench_robustness.cpp)
target_link_libraries(bench_robustness PRIVATE sdmesh::sdmesh sdmesh_warnings)
target_include_directories(bench_robustness PRIVATE ${PROJECT_SOURCE_DIR})

# The certificate against the mesh stage (issue 16, item 5): validate() and mesh()
# on the sphere cap at 10^5 and 10^6 points, 1 and 2 threads, and their ratio.
add_executable(bench_validate bench_validate.cpp)
target_link_libraries(bench_validate PRIVATE sdmesh::sdmesh benchmark::benchmark TBB::tbb sdmesh_warnings)
target_include_directories(bench_validate PRIVATE ${PROJECT_SOURCE_DIR})
