# The Python package sdmesh: the extension module sdmesh._sdmesh (pybind11, on the
# public API and its Eigen overloads) and the pure-Python package around it, laid
# out in build/python/sdmesh so that PYTHONPATH=build/python imports it, and
# installed into SDMESH_PYTHON_INSTALL_DIR. Missing pybind11, numpy (or, with the
# tests, pytest and meshio) stop the configure step: nothing is skipped.
include(GNUInstallDirs)

# The interpreter whose packages we depend on: Debian's python3 (python3-numpy,
# python3-pytest, python3-meshio) unless Python_EXECUTABLE names another; a python3
# first on PATH (pyenv, a venv) would otherwise be found without them.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the sdmesh package is built for")
endif()
find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module NumPy)
find_package(pybind11 2.10 CONFIG REQUIRED)

set(_sdmesh_python_modules numpy)
if(SDMESH_BUILD_TESTS)
  list(APPEND _sdmesh_python_modules pytest meshio)
endif()
foreach(module ${_sdmesh_python_modules})
  execute_process(COMMAND ${Python_EXECUTABLE} -c "import ${module}" RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "sdmesh: ${Python_EXECUTABLE} cannot import ${module} (Debian: apt-get install "
                        "python3-${module}; scripts/setup.sh installs it), or configure with -DSDMESH_PYTHON=OFF")
  endif()
endforeach()

# Where `cmake --install` puts the package: Debian's python3 searches
# PREFIX/lib/python3.X/dist-packages for both /usr and /usr/local.
set(SDMESH_PYTHON_INSTALL_DIR "lib/python3.${Python_VERSION_MINOR}/dist-packages"
    CACHE STRING "Install folder of the sdmesh Python package, relative to the prefix")

set(_pkg ${PROJECT_BINARY_DIR}/python/sdmesh)
pybind11_add_module(_sdmesh MODULE module.cpp)
target_link_libraries(_sdmesh PRIVATE sdmesh::sdmesh sdmesh_warnings)
set_target_properties(_sdmesh PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${_pkg})

# The pure-Python part and its stubs, copied beside the extension (a change to one
# re-runs the configure step, which copies it again).
set(_sdmesh_python_files
  __init__.py __init__.pyi __main__.py _errors.py _model.py _mesh.py generate.py generate.pyi py.typed)
foreach(f ${_sdmesh_python_files})
  configure_file(sdmesh/${f} ${_pkg}/${f} COPYONLY)
endforeach()

# python3 -m sdmesh runs the CLI: its place relative to the package, in the build
# tree and once installed.
file(RELATIVE_PATH SDMESH_CLI_RELATIVE ${_pkg} ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/sdmesh)
configure_file(sdmesh/_cli.py.in ${_pkg}/_cli.py @ONLY)
file(RELATIVE_PATH SDMESH_CLI_RELATIVE /prefix/${SDMESH_PYTHON_INSTALL_DIR}/sdmesh
     /prefix/${CMAKE_INSTALL_BINDIR}/sdmesh)
configure_file(sdmesh/_cli.py.in ${PROJECT_BINARY_DIR}/python/install/_cli.py @ONLY)

install(TARGETS _sdmesh LIBRARY DESTINATION ${SDMESH_PYTHON_INSTALL_DIR}/sdmesh)
list(TRANSFORM _sdmesh_python_files PREPEND sdmesh/ OUTPUT_VARIABLE _sources)
install(FILES ${_sources} ${PROJECT_BINARY_DIR}/python/install/_cli.py
        DESTINATION ${SDMESH_PYTHON_INSTALL_DIR}/sdmesh)

if(SDMESH_BUILD_TESTS AND NOT SDMESH_BUILD_CLI)
  message(FATAL_ERROR "sdmesh: the Python tests compare with the CLI and run python3 -m sdmesh: "
                      "SDMESH_BUILD_TESTS with SDMESH_PYTHON needs SDMESH_BUILD_CLI")
endif()
if(SDMESH_BUILD_TESTS)
  # One ctest entry per test file, so that ctest -j runs them side by side.
  foreach(t test_model test_mesh test_threads test_cli test_api test_install)
    add_test(NAME python_${t}
      COMMAND ${Python_EXECUTABLE} -m pytest -p no:cacheprovider -q ${CMAKE_CURRENT_SOURCE_DIR}/tests/${t}.py)
    set_tests_properties(python_${t} PROPERTIES ENVIRONMENT
      "PYTHONPATH=${PROJECT_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1;SDMESH_CLI=$<TARGET_FILE:sdmesh_cli>;SDMESH_TEST_DATA=${PROJECT_SOURCE_DIR}/tests/data;SDMESH_BUILD=${PROJECT_BINARY_DIR};SDMESH_SOURCE=${PROJECT_SOURCE_DIR};CMAKE_COMMAND=${CMAKE_COMMAND}")
  endforeach()
endif()
