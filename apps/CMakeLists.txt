# The sdmesh command line. CLI11 (arguments, subcommands, help) and nlohmann-json
# (the --report files) are the CLI's alone: the library never sees them.
find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

add_executable(sdmesh_cli
  main.cpp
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
set_target_properties(sdmesh_cli PROPERTIES OUTPUT_NAME sdmesh)
target_link_libraries(sdmesh_cli PRIVATE
  sdmesh::sdmesh sdmesh_tools TBB::tbb CLI11::CLI11 nlohmann_json::nlohmann_json sdmesh_warnings)
target_include_directories(sdmesh_cli PRIVATE ${PROJECT_SOURCE_DIR})
