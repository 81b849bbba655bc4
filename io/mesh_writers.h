#pragma once
/// The triangle-mesh writers, one file a format (io/write_<format>.cpp), and what
/// they share; write_mesh() (io/write_mesh.cpp) checks the result and picks one by
/// the file's extension. Vertex i is model point i in every format but STL.
#include <array>
#include <cstdint>
#include <cstddef>
#include <string_view>

#include <sdmesh/io.h>
#include <sdmesh/mesh.h>
#include <sdmesh/model.h>

#include "io/msh_layout.h"  // put_xyz
#include "io/progress_ticker.h"
#include "io/write_file_atomic.h"

namespace sdmesh::detail {

/// Each writer reports its records to tick: a point or a triangle line, one unit
/// each, tick.at(records so far) (WriteOptions::progress; its total is the caller's).
using MeshWriter = void (*)(TextWriter& out, const Model& model, const MeshResult& result, ProgressTicker& tick);

void write_obj(TextWriter& out, const Model& model, const MeshResult& result, ProgressTicker& tick);  ///< Wavefront .obj
void write_off(TextWriter& out, const Model& model, const MeshResult& result, ProgressTicker& tick);  ///< .off
void write_ply(TextWriter& out, const Model& model, const MeshResult& result, ProgressTicker& tick);  ///< ASCII .ply, patch tag per face
void write_stl(TextWriter& out, const Model& model, const MeshResult& result, ProgressTicker& tick);  ///< ASCII .stl
void write_vtk(TextWriter& out, const Model& model, const MeshResult& result, ProgressTicker& tick);  ///< legacy ASCII .vtk, patch_tag cell data
void write_msh(TextWriter& out, const Model& model, const MeshResult& result, ProgressTicker& tick);  ///< Gmsh .msh 4.1 ASCII

inline void put_point(TextWriter& out, const Point3& p) {
  put_xyz(out, p);
  out.put('\n');
}

// "a b c" of a triangle, numbered from first.
inline void put_indices(TextWriter& out, const std::array<std::uint32_t, 3>& t, long long first) {
  out.put_integer(t[0] + first);
  out.put(' ');
  out.put_integer(t[1] + first);
  out.put(' ');
  out.put_integer(t[2] + first);
}

inline void put_triangle(TextWriter& out, const std::array<std::uint32_t, 3>& t, long long first) {
  put_indices(out, t, first);
  out.put('\n');
}

inline long long count(std::size_t n) { return static_cast<long long>(n); }

/// Every point, "prefix x y z" a line, formatted in parallel (TextWriter::put_each);
/// the ticker at the points done.
inline void put_points(TextWriter& out, const Model& model, std::string_view prefix, ProgressTicker& tick) {
  out.put_each(
      model.points.size(),
      [&](TextWriter& w, std::size_t i) {
        w.put(prefix);
        put_point(w, model.points[i]);
      },
      [&](std::size_t k) { tick.at(k); });
}

/// Every triangle, "prefix a b c" a line numbered from first, in parallel; the
/// ticker at done_before + the triangles done.
inline void put_triangles(TextWriter& out, const MeshResult& result, std::string_view prefix, long long first,
                          ProgressTicker& tick, std::size_t done_before) {
  out.put_each(
      result.triangles.size(),
      [&](TextWriter& w, std::size_t t) {
        w.put(prefix);
        put_triangle(w, result.triangles[t], first);
      },
      [&](std::size_t k) { tick.at(done_before + k); });
}

/// The tag of triangle t's patch.
inline int tag_of(const Model& model, const MeshResult& result, std::size_t t) {
  return model.patches[result.triangle_patch[t]].tag;
}

}  // namespace sdmesh::detail
