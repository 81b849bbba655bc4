# patches: the multipatch model and the patches' domains (core's problems).
sdmesh_module_library(sdmesh_patches
  model.cpp
  prepared_model.cpp
  loop_orientation.cpp
  plane_domain.cpp
  surface_domain.cpp
  planar_faces.cpp
)
