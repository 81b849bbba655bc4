target_sources(sdmesh_tests PRIVATE
  model_test.cpp
  prepared_model_test.cpp
  plane_domain_test.cpp
  embedded_test.cpp
  embedded_surface_test.cpp
)
