// Legacy ASCII .vtk: an unstructured grid of triangles (cell type 5) with the patch tag as cell data.
#include "io/mesh_writers.h"

namespace sdmesh::detail {

void write_vtk(TextWriter& out, const Model& model, const MeshResult& result, ProgressTicker& tick) {
  const std::size_t m = result.triangles.size();
  out.put("# vtk DataFile Version 3.0\nsdmesh\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS ");
  out.put_integer(count(model.points.size()));
  out.put(" double\n");
  std::size_t done = 0;
  for (const Point3& p : model.points) {
    put_point(out, p);
    tick.at(++done);
  }
  out.put("CELLS ");
  out.put_integer(count(m));
  out.put(' ');
  out.put_integer(4 * count(m));
  out.put('\n');
  for (const auto& t : result.triangles) {  // a triangle counts here; its type and tag follow
    out.put("3 ");
    put_triangle(out, t, 0);
    tick.at(++done);
  }
  out.put("CELL_TYPES ");
  out.put_integer(count(m));
  out.put('\n');
  for (std::size_t t = 0; t < m; ++t) out.put("5\n");
  out.put("CELL_DATA ");
  out.put_integer(count(m));
  out.put("\nSCALARS patch_tag int 1\nLOOKUP_TABLE default\n");
  for (std::size_t t = 0; t < m; ++t) {
    out.put_integer(tag_of(model, result, t));
    out.put('\n');
  }
}

}  // namespace sdmesh::detail
