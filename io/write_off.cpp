// .off: the counts, the points, "3 a b c" per triangle (from 0).
#include "io/mesh_writers.h"

namespace sdmesh::detail {

void write_off(TextWriter& out, const Model& model, const MeshResult& result, ProgressTicker& tick) {
  out.put("OFF\n");
  out.put_integer(count(model.points.size()));
  out.put(' ');
  out.put_integer(count(result.triangles.size()));
  out.put(" 0\n");
  put_points(out, model, "", tick);
  put_triangles(out, result, "3 ", 0, tick, model.points.size());
}

}  // namespace sdmesh::detail
