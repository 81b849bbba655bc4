# io: readers and writers. TBB for the MPC reader only: it parses its records in
# parallel chunks (reading 10^7 points is the CLI's longest stage after meshing),
# and a loop through parallel/ would make io and parallel depend on each other.
sdmesh_module_library(sdmesh_io
  text_scanner.cpp
  read_model.cpp
  read_mpc.cpp
  read_poly.cpp
  read_msh.cpp
  msh_embedded.cpp
  read_mesh.cpp
  read_obj.cpp
  read_off.cpp
  write_mesh.cpp
  write_obj.cpp
  write_off.cpp
  write_ply.cpp
  write_stl.cpp
  write_vtk.cpp
  write_msh.cpp
  write_mpc.cpp
  write_svg.cpp
  write_front_obj.cpp
  write_file_atomic.cpp
)
target_link_libraries(sdmesh_io PRIVATE TBB::tbb)
