target_sources(sdmesh PRIVATE
  text_scanner.cpp
  read_model.cpp
  read_mpc.cpp
  read_poly.cpp
  read_msh.cpp
  read_mesh.cpp
  write_mesh.cpp
  write_mpc.cpp
  write_svg.cpp
  write_front_obj.cpp
  write_file_atomic.cpp
)
