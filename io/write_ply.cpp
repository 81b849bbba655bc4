// ASCII .ply: double x y z per vertex, the face list with an int patch tag per face.
#include "io/mesh_writers.h"

namespace sdmesh::detail {

void write_ply(TextWriter& out, const Model& model, const MeshResult& result, ProgressTicker& tick) {
  out.put("ply\nformat ascii 1.0\ncomment sdmesh\nelement vertex ");
  out.put_integer(count(model.points.size()));
  out.put("\nproperty double x\nproperty double y\nproperty double z\nelement face ");
  out.put_integer(count(result.triangles.size()));
  out.put("\nproperty list uchar int vertex_indices\nproperty int patch\nend_header\n");
  const std::size_t n = model.points.size();
  put_points(out, model, "", tick);
  out.put_each(
      result.triangles.size(),
      [&](TextWriter& w, std::size_t t) {
        w.put("3 ");
        put_indices(w, result.triangles[t], 0);
        w.put(' ');
        w.put_integer(tag_of(model, result, t));
        w.put('\n');
      },
      [&](std::size_t k) { tick.at(n + k); });
}

}  // namespace sdmesh::detail
