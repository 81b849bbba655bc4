# parallel: patches on TBB, orientation, the OpenMesh half-edges and stitching,
# batches of files.
sdmesh_module_library(sdmesh_parallel
  mesh.cpp
  mesh_patch.cpp
  half_edges.cpp
  orient.cpp
  stitch.cpp
  mesh_files.cpp
)
target_link_libraries(sdmesh_parallel PRIVATE TBB::tbb OpenMeshCore)
