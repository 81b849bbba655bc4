target_sources(sdmesh_tests PRIVATE
  read_mpc_test.cpp
  read_poly_test.cpp
  read_msh_test.cpp
  read_mesh_test.cpp
  write_mesh_test.cpp
  roundtrip_test.cpp
  cad_msh_test.cpp
)
