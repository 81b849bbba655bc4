# check: the certificate of a mesh against its model. TBB: validate() runs its
# passes in parallel (at 10^6 points it took longer than meshing on one thread), and
# a loop through parallel/ would make check and parallel depend on each other.
sdmesh_module_library(sdmesh_check
  validate.cpp
  validation_summary.cpp
  self_intersection.cpp
  projection_certificate.cpp
)
target_link_libraries(sdmesh_check PRIVATE TBB::tbb)
