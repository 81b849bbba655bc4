# End-to-end tests of the sdmesh command line: they run the built binary.
target_sources(sdmesh_tests PRIVATE cli_test.cpp bad_input_test.cpp batch_shard_test.cpp progress_bar_test.cpp huge_heap_test.cpp)
target_compile_definitions(sdmesh_tests PRIVATE SDMESH_CLI_PATH="$<TARGET_FILE:sdmesh_cli>")
# progress_bar_test also calls the bar's line formatting (apps/progress_bar.h).
target_link_libraries(sdmesh_tests PRIVATE sdmesh_commands)
add_dependencies(sdmesh_tests sdmesh_cli)
