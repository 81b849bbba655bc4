find_package(Catch2 2 REQUIRED)
include(Catch)

add_executable(sdmesh_tests tests_main.cpp)
target_link_libraries(sdmesh_tests PRIVATE sdmesh::sdmesh Catch2::Catch2 TBB::tbb sdmesh_warnings)
# Tests may reach private module headers (core/, io/, ...).
target_include_directories(sdmesh_tests PRIVATE ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(sdmesh_tests PRIVATE SDMESH_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  SDMESH_TEST_SOURCE="${CMAKE_CURRENT_SOURCE_DIR}")

add_subdirectory(core)
add_subdirectory(io)
add_subdirectory(patches)
add_subdirectory(check)
add_subdirectory(generate)
add_subdirectory(parallel)
if(SDMESH_BUILD_CLI)
  add_subdirectory(apps)
  if(SDMESH_BUILD_MPI)
    add_subdirectory(distributed)
  endif()
endif()

catch_discover_tests(sdmesh_tests)

# Install into a scratch prefix, then build and run a consumer with find_package.
add_test(NAME find_package_consumer
  COMMAND ${CMAKE_COMMAND}
    -DSOURCE=${PROJECT_SOURCE_DIR} -DBUILD=${PROJECT_BINARY_DIR}
    -DSCRATCH=${CMAKE_CURRENT_BINARY_DIR}/find_package
    -P ${CMAKE_CURRENT_SOURCE_DIR}/find_package/run.cmake)
