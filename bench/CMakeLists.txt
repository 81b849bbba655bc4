add_executable(bench_plane_mesher bench_plane_mesher.cpp)
target_link_libraries(bench_plane_mesher PRIVATE sdmesh::sdmesh benchmark::benchmark sdmesh_warnings)
target_include_directories(bench_plane_mesher PRIVATE ${PROJECT_SOURCE_DIR})

add_executable(bench_surface_mesher bench_surface_mesher.cpp)
target_link_libraries(bench_surface_mesher PRIVATE sdmesh::sdmesh benchmark::benchmark sdmesh_warnings)
target_include_directories(bench_surface_mesher PRIVATE ${PROJECT_SOURCE_DIR})
