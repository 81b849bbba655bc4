// Wavefront .obj: "v x y z" per point, "f a b c" per triangle (from 1).
#include "io/mesh_writers.h"

namespace sdmesh::detail {

void write_obj(TextWriter& out, const Model& model, const MeshResult& result, ProgressTicker& tick) {
  std::size_t done = 0;
  for (const Point3& p : model.points) {
    out.put("v ");
    put_point(out, p);
    tick.at(++done);
  }
  for (const auto& t : result.triangles) {
    out.put("f ");
    put_triangle(out, t, 1);
    tick.at(++done);
  }
}

}  // namespace sdmesh::detail
