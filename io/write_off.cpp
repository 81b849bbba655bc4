// .off: the counts, the points, "3 a b c" per triangle (from 0).
#include "io/mesh_writers.h"

namespace sdmesh::detail {

void write_off(TextWriter& out, const Model& model, const MeshResult& result, ProgressTicker& tick) {
  out.put("OFF\n");
  out.put_integer(count(model.points.size()));
  out.put(' ');
  out.put_integer(count(result.triangles.size()));
  out.put(" 0\n");
  std::size_t done = 0;
  for (const Point3& p : model.points) {
    put_point(out, p);
    tick.at(++done);
  }
  for (const auto& t : result.triangles) {
    out.put("3 ");
    put_triangle(out, t, 0);
    tick.at(++done);
  }
}

}  // namespace sdmesh::detail
