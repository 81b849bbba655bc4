// Wavefront .obj: "v x y z" per point, "f a b c" per triangle (from 1).
#include "io/mesh_writers.h"

namespace sdmesh::detail {

void write_obj(TextWriter& out, const Model& model, const MeshResult& result, ProgressTicker& tick) {
  const std::size_t n = model.points.size();
  out.put_each(
      n,
      [&](TextWriter& w, std::size_t i) {
        w.put("v ");
        put_point(w, model.points[i]);
      },
      [&](std::size_t k) { tick.at(k); });
  out.put_each(
      result.triangles.size(),
      [&](TextWriter& w, std::size_t t) {
        w.put("f ");
        put_triangle(w, result.triangles[t], 1);
      },
      [&](std::size_t k) { tick.at(n + k); });
}

}  // namespace sdmesh::detail
