// Builds a model in memory, meshes it through the installed library and checks it;
// then meshes it again through the Eigen overload (sdmesh/eigen.h, Eigen found by
// sdmeshConfig) and checks the matrices.
#include <cstdio>
#include <vector>

#include <sdmesh/eigen.h>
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

  // The same square, libigl style: V (5 x 3), F and the patch of each row of F.
  sdmesh::PointMatrix v(5, 3);
  v << 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0.5, 0.4, 0;
  sdmesh::TriangleMatrix f;
  Eigen::VectorXi fp;
  sdmesh::mesh(v, m.curves, m.patches, f, fp);  // one patch: owners derived
  std::vector<int> used(5, 0);
  bool eigen_ok = f.rows() == 4 && fp.size() == 4 && (fp.array() == 0).all();
  for (Eigen::Index t = 0; t < f.rows() && eigen_ok; ++t)
    for (Eigen::Index k = 0; k < 3; ++k) {
      eigen_ok = eigen_ok && f(t, k) >= 0 && f(t, k) < 5 && f(t, k) == static_cast<int>(r.triangles[t][k]);
      if (eigen_ok) used[f(t, k)] = 1;
    }
  for (int u : used) eigen_ok = eigen_ok && u == 1;  // every point a vertex
  std::printf("eigen: %ld triangles, %s\n", static_cast<long>(f.rows()), eigen_ok ? "ok" : "FAIL");
  return ok && eigen_ok ? 0 : 1;
}
