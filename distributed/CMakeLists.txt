# distributed: sdmesh-mpi, the CLI's mesh and batch over MPI ranks (Open MPI from
# Debian). The only folder that may include mpi.h (cmake/layers.cmake); the sdmesh
# library never links MPI. sdmesh::distributed is the ranks' side (commands.h);
# sdmesh-mpi runs the CLI's commands (sdmesh_commands) on rank 0 with it.
add_library(sdmesh_distributed STATIC
  comm.cpp
  patch_codec.cpp
  mesh_on_ranks.cpp
  mesh_partitioned.cpp
  write_msh_part.cpp
  batch_on_ranks.cpp
  serve.cpp
)
add_library(sdmesh::distributed ALIAS sdmesh_distributed)
target_link_libraries(sdmesh_distributed
  PUBLIC sdmesh_commands MPI::MPI_CXX
  PRIVATE sdmesh_module TBB::tbb OpenMeshCore)

add_executable(sdmesh_mpi main.cpp)
set_target_properties(sdmesh_mpi PROPERTIES OUTPUT_NAME sdmesh-mpi)
target_link_libraries(sdmesh_mpi PRIVATE sdmesh_distributed sdmesh_warnings)
