target_sources(sdmesh PRIVATE
  mesh.cpp
  orient.cpp
  stitch.cpp
)
