target_sources(sdmesh_tests PRIVATE
  surface_generators_test.cpp
)
