# sdmesh-mpi end to end: mpirun -np 2 and -np 3 on loopback, outputs compared byte
# for byte with the single-node CLI. A test executable of its own, built with
# sdmesh-mpi only (the sanitizer stages build sdmesh_tests alone). Where MPI is
# missing, one test fails and says so: a missing mpirun is never a skip.
if(NOT SDMESH_HAVE_MPI)
  add_test(NAME sdmesh_mpi_missing
    COMMAND sh -c "echo 'sdmesh-mpi not built: MPI not found (install openmpi-bin libopenmpi-dev)' >&2; exit 1")
  return()
endif()
add_executable(sdmesh_mpi_tests ../tests_main.cpp mpi_test.cpp patch_codec_test.cpp)
target_link_libraries(sdmesh_mpi_tests PRIVATE sdmesh_distributed sdmesh_module Catch2::Catch2 sdmesh_warnings)
target_include_directories(sdmesh_mpi_tests PRIVATE ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(sdmesh_mpi_tests PRIVATE
  SDMESH_CLI_PATH="$<TARGET_FILE:sdmesh_cli>"
  SDMESH_MPI_PATH="$<TARGET_FILE:sdmesh_mpi>"
  SDMESH_MPIEXEC="${MPIEXEC_EXECUTABLE}"
  SDMESH_MSH_PARTS_EQUAL="${CMAKE_CURRENT_SOURCE_DIR}/msh_parts_equal.py")
add_dependencies(sdmesh_mpi_tests sdmesh_cli sdmesh_mpi)
catch_discover_tests(sdmesh_mpi_tests)
