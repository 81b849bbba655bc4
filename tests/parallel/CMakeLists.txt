target_sources(sdmesh_tests PRIVATE stitch_test.cpp)
