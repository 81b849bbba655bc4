# The layers the build enforces (docs/architecture.md). Every #include of every
# source and header in a module's folder must name a module or a library that the
# module may use; anything else stops the configure step with the file, the line
# and the rule. A third-party header found in the system include path would
# otherwise compile anywhere, so the rule is on the includes themselves.
#
# What a module may include: its own folder, the folders listed, the public
# headers (sdmesh/) where listed, and the C++ and system headers, except where a
# module is kept from files (core: no <fstream>, <cstdio>, <filesystem>).
set(_layers_core core)
# patches: TBB for the plane domain's point-in-domain check (10^6 points in one
# patch: 44 ms serial before the pieces could start, docs/performance.md).
set(_layers_patches core patches sdmesh tbb)
set(_layers_check core patches check sdmesh tbb)
set(_layers_generate core patches generate sdmesh)
set(_layers_io core patches io sdmesh tbb)
set(_layers_parallel core patches check io parallel sdmesh tbb)
set(_layers_tools tools)
set(_layers_apps core patches check generate io parallel apps tools sdmesh tbb CLI nlohmann)
# sdmesh-mpi: the CLI's commands (apps/) over MPI ranks; the one folder with MPI.
set(_layers_distributed core patches check io parallel apps tools distributed sdmesh tbb CLI mpi)
set(_layers_include sdmesh OpenMesh)
# python/ (the extension module) is a host of the public API like any other: the
# public headers and pybind11, nothing private.
set(_layers_python sdmesh pybind11)
# Libraries a single file owns: the one place each may be included. Eigen has one
# owner per use: the recovery's eigen solve, the public header of the Eigen
# overloads of mesh() (include/sdmesh/eigen.h), their implementation, and the
# Python binding, which hands numpy arrays to those overloads as Eigen::Ref
# (pybind11/eigen.h, the other way in to Eigen) without a copy.
set(_layers_owner_Eigen core/front_recovery.cpp include/sdmesh/eigen.h parallel/mesh_eigen.cpp python/module.cpp)
# The headers that bring Eigen in: only its owners may include them either.
set(_layers_eigen_headers sdmesh/eigen.h pybind11/eigen.h)
set(_layers_owner_nanoflann core/spatial_index.cpp)
set(_layers_owner_OpenMesh include/sdmesh/trimesh.h)
# The public headers that expose OpenMesh: for the modules that link it.
set(_layers_openmesh_headers sdmesh/trimesh.h sdmesh/openmesh.h)
set(_layers_openmesh_users parallel apps include)
set(_layers_no_files_core fstream cstdio filesystem)

function(_sdmesh_check_layers)
  set(errors "")
  foreach(module core patches check generate io parallel tools apps distributed include python)
    set(dir ${PROJECT_SOURCE_DIR}/${module})
    if(module STREQUAL "include")
      set(dir ${PROJECT_SOURCE_DIR}/include/sdmesh)
    endif()
    if(NOT IS_DIRECTORY ${dir})
      continue()
    endif()
    file(GLOB files RELATIVE ${PROJECT_SOURCE_DIR} ${dir}/*.cpp ${dir}/*.h)
    foreach(rel ${files})
      file(STRINGS ${PROJECT_SOURCE_DIR}/${rel} lines REGEX "^[ \t]*#[ \t]*include")
      set(n 0)
      foreach(line ${lines})
        if(NOT line MATCHES "#[ \t]*include[ \t]*[<\"]([^>\"]+)[>\"]")
          continue()
        endif()
        set(header ${CMAKE_MATCH_1})
        string(REGEX MATCH "^[^/]+" top "${header}")
        if(header IN_LIST _layers_openmesh_headers AND NOT module IN_LIST _layers_openmesh_users)
          string(APPEND errors "  ${rel}: #include \"${header}\": OpenMesh is for ${_layers_openmesh_users} only\n")
          continue()
        endif()
        if(header IN_LIST _layers_eigen_headers AND NOT rel IN_LIST _layers_owner_Eigen)
          string(APPEND errors "  ${rel}: #include <${header}>: only ${_layers_owner_Eigen} may include Eigen\n")
          continue()
        endif()
        set(what "")
        if(header MATCHES "/")
          set(what ${top})
        elseif(header MATCHES "^nanoflann")
          set(what nanoflann)
        elseif(header MATCHES "^mpi")
          set(what mpi)  # mpi.h, mpi++.h: distributed/ only
        elseif(module STREQUAL "core" AND header IN_LIST _layers_no_files_core)
          string(APPEND errors "  ${rel}: #include <${header}>: core reads and writes no files\n")
          continue()
        else()
          continue()  # a C++ or C header
        endif()
        if(what STREQUAL "sys")
          continue()  # POSIX headers (sys/mman.h, sys/stat.h)
        endif()
        if(DEFINED _layers_owner_${what})
          if(NOT rel IN_LIST _layers_owner_${what})
            string(APPEND errors "  ${rel}: #include <${header}>: only ${_layers_owner_${what}} may include ${what}\n")
          endif()
          continue()
        endif()
        if(NOT what IN_LIST _layers_${module})
          string(APPEND errors "  ${rel}: #include \"${header}\": ${module} may include ${_layers_${module}} only\n")
        endif()
      endforeach()
    endforeach()
  endforeach()
  if(errors)
    message(FATAL_ERROR "sdmesh: includes that cross the layers (cmake/layers.cmake):\n${errors}")
  endif()
endfunction()

_sdmesh_check_layers()
