#pragma once
// Counts on a stitched OpenMesh mesh, for the tests.
#include <cstddef>

#include <sdmesh/trimesh.h>

namespace sdmesh::test {

inline std::size_t n_boundary_halfedges(const TriMesh& mesh) {
  std::size_t n = 0;
  for (auto h : mesh.halfedges()) n += mesh.is_boundary(h) ? 1 : 0;
  return n;
}

inline long euler(const TriMesh& mesh) {
  return static_cast<long>(mesh.n_vertices()) - static_cast<long>(mesh.n_edges()) +
         static_cast<long>(mesh.n_faces());
}

}  // namespace sdmesh::test
