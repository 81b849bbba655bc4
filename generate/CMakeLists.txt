# generate: models made instead of read.
sdmesh_module_library(sdmesh_generate
  generators.cpp
  surface_generators.cpp
  hard_clouds.cpp
)
