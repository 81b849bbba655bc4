// Legacy ASCII .vtk: an unstructured grid of triangles (cell type 5) with the patch tag as cell data.
#include "io/mesh_writers.h"

namespace sdmesh::detail {

void write_vtk(TextWriter& out, const Model& model, const MeshResult& result, ProgressTicker& tick) {
  const std::size_t m = result.triangles.size();
  out.put("# vtk DataFile Version 3.0\nsdmesh\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS ");
  out.put_integer(count(model.points.size()));
  out.put(" double\n");
  put_points(out, model, "", tick);
  out.put("CELLS ");
  out.put_integer(count(m));
  out.put(' ');
  out.put_integer(4 * count(m));
  out.put('\n');
  put_triangles(out, result, "3 ", 0, tick, model.points.size());  // a triangle counts here; its type and tag follow
  out.put("CELL_TYPES ");
  out.put_integer(count(m));
  out.put('\n');
  for (std::size_t t = 0; t < m; ++t) out.put("5\n");
  out.put("CELL_DATA ");
  out.put_integer(count(m));
  out.put("\nSCALARS patch_tag int 1\nLOOKUP_TABLE default\n");
  out.put_each(m, [&](TextWriter& w, std::size_t t) {
    w.put_integer(tag_of(model, result, t));
    w.put('\n');
  });
}

}  // namespace sdmesh::detail
