target_sources(sdmesh_tests PRIVATE
  read_mpc_test.cpp
  read_poly_test.cpp
  read_msh_test.cpp
  read_mesh_test.cpp
  write_mesh_test.cpp
  progress_ticker_test.cpp
  roundtrip_test.cpp
  cad_msh_test.cpp
  msh_embedded_test.cpp
  volume_fill_test.cpp
  write_svg_test.cpp
)
# Replays the fuzz corpora (tests/fuzz) through the fuzz targets' own bodies.
target_sources(sdmesh_tests PRIVATE
  fuzz_regressions_test.cpp
  ${PROJECT_SOURCE_DIR}/tests/fuzz/fuzz_targets.cpp
)
target_compile_definitions(sdmesh_tests PRIVATE SDMESH_FUZZ_DIR="${PROJECT_SOURCE_DIR}/tests/fuzz")
