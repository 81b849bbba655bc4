# A tiny consumer of the installed package: find_package(sdmesh), link, run.
cmake_minimum_required(VERSION 3.20)
project(sdmesh_consumer LANGUAGES CXX)
find_package(sdmesh REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE sdmesh::sdmesh)
