target_sources(sdmesh PRIVATE
  model.cpp
  prepared_model.cpp
  plane_domain.cpp
  surface_domain.cpp
  validate.cpp
  validation_summary.cpp
  self_intersection.cpp
  generators.cpp
  surface_generators.cpp
  hard_clouds.cpp
)
