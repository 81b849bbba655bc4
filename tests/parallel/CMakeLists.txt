target_sources(sdmesh_tests PRIVATE stitch_test.cpp seams_test.cpp trimesh_build_test.cpp
  orientation_test.cpp mesh_files_test.cpp mesh_eigen_test.cpp)
