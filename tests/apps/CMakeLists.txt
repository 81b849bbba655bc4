# End-to-end tests of the sdmesh command line: they run the built binary.
target_sources(sdmesh_tests PRIVATE cli_test.cpp bad_input_test.cpp batch_shard_test.cpp)
target_compile_definitions(sdmesh_tests PRIVATE SDMESH_CLI_PATH="$<TARGET_FILE:sdmesh_cli>")
add_dependencies(sdmesh_tests sdmesh_cli)
