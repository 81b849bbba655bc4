add_executable(sdmesh_cli main.cpp cli.cpp bench_cmd.cpp progress_bar.cpp)
set_target_properties(sdmesh_cli PROPERTIES OUTPUT_NAME sdmesh)
target_link_libraries(sdmesh_cli PRIVATE sdmesh::sdmesh TBB::tbb sdmesh_warnings)
target_include_directories(sdmesh_cli PRIVATE ${PROJECT_SOURCE_DIR})
