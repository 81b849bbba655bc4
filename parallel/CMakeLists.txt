target_sources(sdmesh PRIVATE
  mesh.cpp
  orient.cpp
  stitch.cpp
  mesh_files.cpp
)
