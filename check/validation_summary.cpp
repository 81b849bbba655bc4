// describe_failures (sdmesh/validate.h): a failed validation in one line.
#include <cstdio>
#include <string>
#include <utility>

#include <sdmesh/mesh.h>
#include <sdmesh/validate.h>

namespace sdmesh {

std::vector<ValidationCount> validation_counts(const ValidationReport& v) {
  return {
      {"lost_points", "lost points", v.n_lost_points},
      {"bad_orientation", "badly oriented triangles", v.n_bad_orientation},
      {"missing_boundary", "missing boundary segments", v.n_missing_boundary},
      {"missing_constraints", "missing embedded segments", v.n_missing_constraints},
      {"nonmanifold_edges", "non-manifold edges", v.n_nonmanifold_edges},
      {"open_interior_edges", "open interior edges", v.n_open_interior_edges},
      {"delaunay_violations", "Delaunay violations", v.n_delaunay_violations},
      {"degenerate", "degenerate triangles", v.n_degenerate},
      {"folds", "folds", v.n_folds},
      {"nonmanifold_vertices", "vertices with several fans", v.n_nonmanifold_vertices},
      {"intersections", "intersecting triangle pairs", v.n_intersections},
      {"foreign_triangles", "triangles in the wrong patch", v.n_foreign_triangles},
      {"bad_euler", "patches with a wrong Euler characteristic", v.n_bad_euler},
  };
}

const char* flip_reason_name(FlipReason r) {
  switch (r) {
    case FlipReason::none: return "none";
    case FlipReason::seams: return "seams";
    case FlipReason::outward: return "outward";
    case FlipReason::inward: return "inward";
  }
  return "none";
}

std::string describe_failures(const ValidationReport& v) {
  std::string s;
  const auto add = [&s](std::size_t n, const char* what) {
    if (n == 0) return;
    if (!s.empty()) s += ", ";
    s += std::to_string(n) + " " + what;
  };
  for (const ValidationCount& c : validation_counts(v)) add(c.count, c.text);
  if (!v.area_matches()) {
    char buf[128];
    std::snprintf(buf, sizeof buf, "mesh area %.9f != domain area %.9f", v.area_mesh, v.area_domain);
    if (!s.empty()) s += ", ";
    s += buf;
  }
  return s.empty() ? "unknown problem" : s;
}

}  // namespace sdmesh
