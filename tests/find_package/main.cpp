// Builds a model in memory, meshes it through the installed library and checks it.
#include <cstdio>

#include <sdmesh/mesh.h>
#include <sdmesh/trimesh.h>
#include <sdmesh/validate.h>

int main() {
  sdmesh::Model m;
  m.points = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0.5, 0.4, 0}};
  m.owner = {-1, -1, -1, -1, 0};
  m.curves.push_back({{0, 1, 2, 3, 0}});
  sdmesh::Patch p;
  p.tag = 7;
  p.loops.push_back({{{0, false}}});
  m.patches.push_back(p);
  const sdmesh::MeshResult r = sdmesh::mesh(m);
  // The stitched OpenMesh mesh comes with the package (OpenMesh found by sdmeshConfig).
  const bool ok = sdmesh::validate(m, r).ok() && r.triangles.size() == 4 && r.mesh &&
                  r.mesh->n_faces() == 4 && r.mesh->n_vertices() == 5 &&
                  r.mesh->point(r.mesh->vertex_handle(4))[1] == 0.4;
  std::printf("%zu triangles, %s\n", r.triangles.size(), ok ? "ok" : "FAIL");
  return ok ? 0 : 1;
}
