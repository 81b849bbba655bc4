// Wavefront .obj: "v x y z" per point, "f a b c" per triangle (from 1).
#include "io/mesh_writers.h"

namespace sdmesh::detail {

void write_obj(TextWriter& out, const Model& model, const MeshResult& result, ProgressTicker& tick) {
  put_points(out, model, "v ", tick);
  put_triangles(out, result, "f ", 1, tick, model.points.size());
}

}  // namespace sdmesh::detail
