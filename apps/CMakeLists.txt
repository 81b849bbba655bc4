# The sdmesh command line. CLI11 (arguments, subcommands, help) and nlohmann-json
# (the --report files) are the CLI's alone: the library never sees them. The
# commands are a library of their own, sdmesh_commands, so that another front-end
# (sdmesh-mpi, distributed/) runs the same parsing, tables, reports and exit codes
# with its own way of meshing (apps/cli.h: MeshFrontEnd, BatchFrontEnd).
find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

add_library(sdmesh_commands STATIC
  run.cpp
  huge_heap.cpp
  options.cpp
  reports.cpp
  progress_bar.cpp
  cmd_mesh.cpp
  cmd_check.cpp
  cmd_generate.cpp
  cmd_demo.cpp
  cmd_batch.cpp
  bench_cmd.cpp
)
target_link_libraries(sdmesh_commands
  PUBLIC sdmesh::sdmesh sdmesh_tools
  PRIVATE TBB::tbb CLI11::CLI11 nlohmann_json::nlohmann_json sdmesh_warnings)
target_include_directories(sdmesh_commands PUBLIC ${PROJECT_SOURCE_DIR})

add_executable(sdmesh_cli main.cpp)
set_target_properties(sdmesh_cli PROPERTIES OUTPUT_NAME sdmesh)
target_link_libraries(sdmesh_cli PRIVATE sdmesh_commands sdmesh_warnings)
