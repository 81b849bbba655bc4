// ASCII .stl: per triangle its unit normal and its three corners (no shared vertices).
#include "io/mesh_writers.h"

#include <algorithm>
#include <cmath>

namespace sdmesh::detail {

namespace {

// The unit normal of triangle abc (right-handed), or 0 0 0 when it has no direction.
Point3 unit_normal(const Point3& a, const Point3& b, const Point3& c) {
  // Scale the edges to at most 1 first, so that neither the cross product nor
  // its length overflows or underflows for extreme coordinates.
  double u[3] = {b.x - a.x, b.y - a.y, b.z - a.z};
  double v[3] = {c.x - a.x, c.y - a.y, c.z - a.z};
  for (double* e : {u, v}) {
    const double m = std::max({std::fabs(e[0]), std::fabs(e[1]), std::fabs(e[2])});
    if (!(m > 0) || !std::isfinite(m)) return {};
    for (int k = 0; k < 3; ++k) e[k] /= m;
  }
  double n[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
  const double m = std::max({std::fabs(n[0]), std::fabs(n[1]), std::fabs(n[2])});
  if (!(m > 0) || !std::isfinite(m)) return {};
  for (double& x : n) x /= m;
  const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  return {n[0] / len, n[1] / len, n[2] / len};
}

}  // namespace

void write_stl(TextWriter& out, const Model& model, const MeshResult& result, ProgressTicker& tick) {
  out.put("solid sdmesh\n");
  out.put_each(
      result.triangles.size(),
      [&](TextWriter& w, std::size_t i) {
        const auto& t = result.triangles[i];
        const Point3& a = model.points[t[0]];
        const Point3& b = model.points[t[1]];
        const Point3& c = model.points[t[2]];
        w.put("facet normal ");
        put_point(w, unit_normal(a, b, c));
        w.put("  outer loop\n");
        for (const Point3* p : {&a, &b, &c}) {
          w.put("    vertex ");
          put_point(w, *p);
        }
        w.put("  endloop\nendfacet\n");
      },
      [&](std::size_t k) { tick.at(k); });
  out.put("endsolid sdmesh\n");
}

}  // namespace sdmesh::detail
