// describe_failures (sdmesh/validate.h): a failed validation in one line.
#include <cstdio>
#include <string>

#include <sdmesh/validate.h>

namespace sdmesh {

std::string describe_failures(const ValidationReport& v) {
  std::string s;
  const auto add = [&s](std::size_t n, const char* what) {
    if (n == 0) return;
    if (!s.empty()) s += ", ";
    s += std::to_string(n) + " " + what;
  };
  add(v.n_lost_points, "lost points");
  add(v.n_bad_orientation, "badly oriented triangles");
  add(v.n_missing_boundary, "missing boundary segments");
  add(v.n_nonmanifold_edges, "non-manifold edges");
  add(v.n_open_interior_edges, "open interior edges");
  add(v.n_delaunay_violations, "Delaunay violations");
  add(v.n_degenerate, "degenerate triangles");
  add(v.n_folds, "folds");
  add(v.n_nonmanifold_vertices, "vertices with several fans");
  add(v.n_intersections, "intersecting triangle pairs");
  add(v.n_foreign_triangles, "triangles in the wrong patch");
  add(v.n_bad_euler, "patches with a wrong Euler characteristic");
  if (!v.area_matches()) {
    char buf[128];
    std::snprintf(buf, sizeof buf, "mesh area %.9f != domain area %.9f", v.area_mesh, v.area_domain);
    if (!s.empty()) s += ", ";
    s += buf;
  }
  return s.empty() ? "unknown problem" : s;
}

}  // namespace sdmesh
