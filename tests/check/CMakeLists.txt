target_sources(sdmesh_tests PRIVATE
  validate_test.cpp
  projection_certificate_test.cpp
)
