// .off: the counts, the points, "3 a b c" per triangle (from 0).
#include "io/mesh_writers.h"

namespace sdmesh::detail {

void write_off(TextWriter& out, const Model& model, const MeshResult& result, ProgressTicker& tick) {
  out.put("OFF\n");
  out.put_integer(count(model.points.size()));
  out.put(' ');
  out.put_integer(count(result.triangles.size()));
  out.put(" 0\n");
  const std::size_t n = model.points.size();
  out.put_each(
      n, [&](TextWriter& w, std::size_t i) { put_point(w, model.points[i]); }, [&](std::size_t k) { tick.at(k); });
  out.put_each(
      result.triangles.size(),
      [&](TextWriter& w, std::size_t t) {
        w.put("3 ");
        put_triangle(w, result.triangles[t], 0);
      },
      [&](std::size_t k) { tick.at(n + k); });
}

}  // namespace sdmesh::detail
