# patches: the multipatch model and the patches' domains (core's problems).
sdmesh_module_library(sdmesh_patches
  model.cpp
  prepared_model.cpp
  loop_orientation.cpp
  plane_domain.cpp
  surface_domain.cpp
  planar_faces.cpp
)
# TBB: the plane domain checks its interior points in parallel (plane_domain.cpp).
target_link_libraries(sdmesh_patches PRIVATE TBB::tbb)
