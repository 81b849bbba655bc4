target_sources(sdmesh PRIVATE
  generators.cpp
  surface_generators.cpp
  hard_clouds.cpp
)
