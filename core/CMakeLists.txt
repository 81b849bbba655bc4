# core: meshing one patch. No TBB, no OpenMesh, no files; Eigen for the recovery's
# best-fit planes (front_recovery.cpp), nanoflann behind spatial_index.cpp.
sdmesh_module_library(sdmesh_core
  predicates.cpp
  spatial_index.cpp
  segment_grid.cpp
  plane_mesher.cpp
  patch_split.cpp
  surface_mesher.cpp
  surface_attempts.cpp
  loop_normals.cpp
  unfold.cpp
  front_recovery.cpp
  surface_checks.cpp
)
target_link_libraries(sdmesh_core PRIVATE Eigen3::Eigen nanoflann::nanoflann)
# Exact arithmetic needs every product rounded on its own: no fused multiply-add.
set_source_files_properties(predicates.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
