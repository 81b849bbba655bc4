// describe_failures (sdmesh/validate.h): a failed validation in one line.
#include <cstdio>
#include <string>
#include <utility>

#include <sdmesh/validate.h>

namespace sdmesh {

std::string describe_failures(const ValidationReport& v) {
  std::string s;
  const auto add = [&s](std::size_t n, const char* what) {
    if (n == 0) return;
    if (!s.empty()) s += ", ";
    s += std::to_string(n) + " " + what;
  };
  // The counts in the order `sdmesh check` prints them.
  const std::pair<std::size_t, const char*> counts[] = {
      {v.n_lost_points, "lost points"},
      {v.n_bad_orientation, "badly oriented triangles"},
      {v.n_missing_boundary, "missing boundary segments"},
      {v.n_nonmanifold_edges, "non-manifold edges"},
      {v.n_open_interior_edges, "open interior edges"},
      {v.n_delaunay_violations, "Delaunay violations"},
      {v.n_degenerate, "degenerate triangles"},
      {v.n_folds, "folds"},
      {v.n_nonmanifold_vertices, "vertices with several fans"},
      {v.n_intersections, "intersecting triangle pairs"},
      {v.n_foreign_triangles, "triangles in the wrong patch"},
      {v.n_bad_euler, "patches with a wrong Euler characteristic"},
  };
  for (const auto& [n, what] : counts) add(n, what);
  if (!v.area_matches()) {
    char buf[128];
    std::snprintf(buf, sizeof buf, "mesh area %.9f != domain area %.9f", v.area_mesh, v.area_domain);
    if (!s.empty()) s += ", ";
    s += buf;
  }
  return s.empty() ? "unknown problem" : s;
}

}  // namespace sdmesh
