target_sources(sdmesh_tests PRIVATE
  predicates_test.cpp
  plane_mesher_test.cpp
  patch_split_test.cpp
  plane_grid_test.cpp
  surface_mesher_test.cpp
  loop_normals_test.cpp
  bounded_work_test.cpp
  degenerate_geometry_test.cpp
  robustness_test.cpp
  surface_checks_test.cpp
  edge_map_test.cpp
  point_grid_test.cpp
  spatial_index_test.cpp
  front_test.cpp
  segment_grid_test.cpp
)
