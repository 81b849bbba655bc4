target_sources(sdmesh PRIVATE
  model.cpp
  prepared_model.cpp
  loop_orientation.cpp
  plane_domain.cpp
  surface_domain.cpp
)
