# check: the certificate of a mesh against its model.
sdmesh_module_library(sdmesh_check
  validate.cpp
  validation_summary.cpp
  self_intersection.cpp
)
