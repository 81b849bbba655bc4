// Writers for triangle meshes: Wavefront .obj and .off, vertex i = input point i.
#include <string>

#include <sdmesh/error.h>
#include <sdmesh/io.h>

#include "io/write_file_atomic.h"

namespace sdmesh {

namespace {

void put_point(detail::TextWriter& out, const Point3& p) {
  out.put_double(p.x);
  out.put(' ');
  out.put_double(p.y);
  out.put(' ');
  out.put_double(p.z);
  out.put('\n');
}

void put_triangle(detail::TextWriter& out, const std::array<std::uint32_t, 3>& t,
                  long long first) {
  out.put_integer(t[0] + first);
  out.put(' ');
  out.put_integer(t[1] + first);
  out.put(' ');
  out.put_integer(t[2] + first);
  out.put('\n');
}

}  // namespace

void write_mesh(const std::string& path, const Model& model, const MeshResult& result) {
  const std::string ext = detail::lowercase_extension(path);
  const bool obj = ext == ".obj";
  if (!obj && ext != ".off") {
    throw InputError(path, 0, "unknown output format '" + ext + "' (expected .obj or .off)");
  }
  const std::size_t n_points = model.points.size();
  for (std::size_t t = 0; t < result.triangles.size(); ++t) {
    for (std::uint32_t v : result.triangles[t]) {
      if (v >= n_points) {
        throw InputError(path, 0, "triangle " + std::to_string(t) + " refers to point " +
                                      std::to_string(v) + ", but the model has " +
                                      std::to_string(n_points) + " points");
      }
    }
  }

  detail::AtomicFile file(path);
  detail::TextWriter out(file);
  if (obj) {
    for (const Point3& p : model.points) {
      out.put("v ");
      put_point(out, p);
    }
    for (const auto& t : result.triangles) {
      out.put("f ");
      put_triangle(out, t, 1);
    }
  } else {
    out.put("OFF\n");
    out.put_integer(static_cast<long long>(n_points));
    out.put(' ');
    out.put_integer(static_cast<long long>(result.triangles.size()));
    out.put(" 0\n");
    for (const Point3& p : model.points) put_point(out, p);
    for (const auto& t : result.triangles) {
      out.put("3 ");
      put_triangle(out, t, 0);
    }
  }
  out.flush();
  file.commit();
}

}  // namespace sdmesh
