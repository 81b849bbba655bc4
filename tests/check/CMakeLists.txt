target_sources(sdmesh_tests PRIVATE
  validate_test.cpp
)
