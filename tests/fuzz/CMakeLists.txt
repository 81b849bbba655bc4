# libFuzzer targets (SDMESH_BUILD_FUZZ=ON, clang only): one per reader and one for
# the mesher on small parsed inputs. tests/fuzz/run.sh builds them in build-fuzz/
# and runs each for a bounded time over its seed corpus (corpus/<target>/).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "SDMESH_BUILD_FUZZ needs clang (libFuzzer); configure with -DCMAKE_CXX_COMPILER=clang++")
endif()

set(SDMESH_FUZZ_SANITIZERS -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
# The library's modules are instrumented for coverage (fuzzer-no-link) and the
# sanitizers (sdmesh_module: what every module is compiled with); every
# executable linking the library in this build then needs the sanitizer runtimes.
target_compile_options(sdmesh_module INTERFACE -fsanitize=fuzzer-no-link ${SDMESH_FUZZ_SANITIZERS})
target_link_options(sdmesh INTERFACE $<BUILD_INTERFACE:-fsanitize=address,undefined>)

# The target bodies, compiled once for all five executables.
add_library(sdmesh_fuzz_targets OBJECT fuzz_targets.cpp)
target_compile_options(sdmesh_fuzz_targets PRIVATE -fsanitize=fuzzer-no-link ${SDMESH_FUZZ_SANITIZERS})
target_link_libraries(sdmesh_fuzz_targets PRIVATE sdmesh::sdmesh sdmesh_warnings)

foreach(target read_mpc read_poly read_msh_ascii read_msh_binary mesh)
  add_executable(fuzz_${target} fuzz_main.cpp $<TARGET_OBJECTS:sdmesh_fuzz_targets>)
  target_compile_definitions(fuzz_${target} PRIVATE SDMESH_FUZZ_TARGET="${target}")
  target_compile_options(fuzz_${target} PRIVATE -fsanitize=fuzzer ${SDMESH_FUZZ_SANITIZERS})
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(fuzz_${target} PRIVATE sdmesh::sdmesh sdmesh_warnings)
endforeach()
