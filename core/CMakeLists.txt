target_sources(sdmesh PRIVATE
  predicates.cpp
  spatial_index.cpp
  segment_grid.cpp
  plane_mesher.cpp
  surface_mesher.cpp
  unfold.cpp
  front_recovery.cpp
  surface_checks.cpp
)
# Exact arithmetic needs every product rounded on its own: no fused multiply-add.
set_source_files_properties(predicates.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
