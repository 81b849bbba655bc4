target_sources(sdmesh_tests PRIVATE stitch_test.cpp seams_test.cpp trimesh_build_test.cpp
  orientation_test.cpp mesh_files_test.cpp mesh_api_test.cpp front_twins_test.cpp)
# The Eigen overloads of mesh() (include/sdmesh/eigen.h, parallel/mesh_eigen.cpp).
target_sources(sdmesh_tests PRIVATE mesh_eigen_test.cpp)
