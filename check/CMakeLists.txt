target_sources(sdmesh PRIVATE
  validate.cpp
  validation_summary.cpp
  self_intersection.cpp
)
