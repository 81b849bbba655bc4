target_sources(sdmesh PRIVATE
  mesh.cpp
  stitch.cpp
)
