// ASCII .ply: double x y z per vertex, the face list with an int patch tag per face.
#include "io/mesh_writers.h"

namespace sdmesh::detail {

void write_ply(TextWriter& out, const Model& model, const MeshResult& result, ProgressTicker& tick) {
  out.put("ply\nformat ascii 1.0\ncomment sdmesh\nelement vertex ");
  out.put_integer(count(model.points.size()));
  out.put("\nproperty double x\nproperty double y\nproperty double z\nelement face ");
  out.put_integer(count(result.triangles.size()));
  out.put("\nproperty list uchar int vertex_indices\nproperty int patch\nend_header\n");
  std::size_t done = 0;
  for (const Point3& p : model.points) {
    put_point(out, p);
    tick.at(++done);
  }
  for (std::size_t t = 0; t < result.triangles.size(); ++t) {
    out.put("3 ");
    put_indices(out, result.triangles[t], 0);
    out.put(' ');
    out.put_integer(tag_of(model, result, t));
    out.put('\n');
    tick.at(++done);
  }
}

}  // namespace sdmesh::detail
