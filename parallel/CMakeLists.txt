# parallel: patches on TBB, orientation, the OpenMesh half-edges and stitching,
# batches of files.
sdmesh_module_library(sdmesh_parallel
  mesh.cpp
  mesh_patch.cpp
  mesh_progress.cpp
  half_edges.cpp
  orient.cpp
  stitch.cpp
  mesh_files.cpp
)
target_link_libraries(sdmesh_parallel PRIVATE TBB::tbb OpenMeshCore)
# The Eigen overloads of mesh() (include/sdmesh/eigen.h): the one parallel/ file
# that includes Eigen (cmake/layers.cmake).
target_sources(sdmesh_parallel PRIVATE mesh_eigen.cpp)
target_link_libraries(sdmesh_parallel PRIVATE Eigen3::Eigen)
