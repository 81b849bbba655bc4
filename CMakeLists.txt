cmake_minimum_required(VERSION 3.20)
project(sdmesh VERSION 0.1.0 LANGUAGES CXX)

if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(SDMESH_TOP_LEVEL ON)
else()
  set(SDMESH_TOP_LEVEL OFF)
endif()

option(SDMESH_BUILD_TESTS "Build the test suite" ${SDMESH_TOP_LEVEL})
option(SDMESH_BUILD_BENCH "Build the benchmarks" ${SDMESH_TOP_LEVEL})
option(SDMESH_BUILD_CLI "Build the sdmesh command-line tool" ${SDMESH_TOP_LEVEL})
option(SDMESH_BUILD_MPI "Build sdmesh-mpi (distributed/) when MPI is found; needs the CLI" ${SDMESH_TOP_LEVEL})
option(SDMESH_STRICT "Treat warnings as errors" OFF)
option(SDMESH_BUILD_FUZZ "Build the libFuzzer targets in tests/fuzz (clang only)" OFF)
# The Python package (python/: pybind11, numpy; tests need pytest and meshio).
# Off in the sanitizer presets: an instrumented extension module does not load
# into an uninstrumented python3.
option(SDMESH_PYTHON "Build the Python package sdmesh into build/python" ${SDMESH_TOP_LEVEL})

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nanoflann REQUIRED)
find_package(TBB REQUIRED)
find_package(OpenMesh REQUIRED)

# Warnings for every target we own.
add_library(sdmesh_warnings INTERFACE)
target_compile_options(sdmesh_warnings INTERFACE -Wall -Wextra $<$<BOOL:${SDMESH_STRICT}>:-Werror>)

# The library: the objects of its modules (docs/architecture.md), one OBJECT target
# a folder, each compiled with only the libraries it may use (below and in each
# folder's CMakeLists.txt); cmake/layers.cmake refuses an include that crosses the
# layers.
add_library(sdmesh)
add_library(sdmesh::sdmesh ALIAS sdmesh)
target_compile_features(sdmesh PUBLIC cxx_std_17)
target_include_directories(sdmesh
  PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:include>)
target_link_libraries(sdmesh PRIVATE TBB::tbb)
# include/sdmesh/openmesh.h exposes the OpenMesh mesh type, so consumers need it too;
# include/sdmesh/eigen.h (the Eigen overloads of mesh()) exposes Eigen's matrices.
target_link_libraries(sdmesh PUBLIC OpenMeshCore Eigen3::Eigen)
set_target_properties(sdmesh PROPERTIES POSITION_INDEPENDENT_CODE ON)

# What every module's objects are compiled with (the fuzz build adds its
# instrumentation here).
add_library(sdmesh_module INTERFACE)
target_compile_features(sdmesh_module INTERFACE cxx_std_17)
target_include_directories(sdmesh_module INTERFACE ${PROJECT_SOURCE_DIR}/include ${PROJECT_SOURCE_DIR})
target_link_libraries(sdmesh_module INTERFACE sdmesh_warnings)

# sdmesh_module_library(NAME sources...): a module's OBJECT target, its objects part
# of sdmesh.
function(sdmesh_module_library name)
  add_library(${name} OBJECT ${ARGN})
  target_link_libraries(${name} PRIVATE sdmesh_module)
  set_target_properties(${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_sources(sdmesh PRIVATE $<TARGET_OBJECTS:${name}>)
endfunction()

include(cmake/layers.cmake)

add_subdirectory(core)
add_subdirectory(patches)
add_subdirectory(check)
add_subdirectory(generate)
add_subdirectory(parallel)
add_subdirectory(io)

if(SDMESH_BUILD_CLI OR SDMESH_BUILD_BENCH)
  add_subdirectory(tools)
endif()
if(SDMESH_BUILD_CLI)
  add_subdirectory(apps)
endif()
# sdmesh-mpi: only where MPI is found (Debian: openmpi-bin libopenmpi-dev, which
# scripts/setup.sh installs); the sdmesh library itself never links MPI.
set(SDMESH_HAVE_MPI OFF)
if(SDMESH_BUILD_CLI AND SDMESH_BUILD_MPI)
  find_package(MPI COMPONENTS CXX)
  if(MPI_CXX_FOUND)
    set(SDMESH_HAVE_MPI ON)
    add_subdirectory(distributed)
  else()
    message(WARNING "sdmesh: MPI not found: sdmesh-mpi is not built and its tests fail "
                    "(install openmpi-bin libopenmpi-dev, or configure with -DSDMESH_BUILD_MPI=OFF)")
  endif()
endif()
if(SDMESH_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SDMESH_PYTHON)
  add_subdirectory(python)
endif()
if(SDMESH_BUILD_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(SDMESH_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()

# Install and export sdmesh::sdmesh so that find_package(sdmesh) works.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(TARGETS sdmesh EXPORT sdmeshTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY include/sdmesh DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
if(SDMESH_BUILD_CLI)
  # The command line, also what `python3 -m sdmesh` runs.
  install(TARGETS sdmesh_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
install(EXPORT sdmeshTargets NAMESPACE sdmesh:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/sdmesh)
configure_package_config_file(cmake/sdmeshConfig.cmake.in
  ${PROJECT_BINARY_DIR}/sdmeshConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/sdmesh)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/sdmeshConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/sdmeshConfig.cmake ${PROJECT_BINARY_DIR}/sdmeshConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/sdmesh)
