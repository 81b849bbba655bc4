// Writers for triangle meshes: Wavefront .obj and .off, vertex i = input point i.
#include <string>

#include <sdmesh/error.h>
#include <sdmesh/io.h>

#include "io/write_file_atomic.h"

namespace sdmesh {

namespace {

using detail::append_double;
using detail::append_integer;

void append_point(std::string& out, const Point3& p) {
  append_double(out, p.x);
  out += ' ';
  append_double(out, p.y);
  out += ' ';
  append_double(out, p.z);
  out += '\n';
}

void append_triangle(std::string& out, const std::array<std::uint32_t, 3>& t, long long first) {
  append_integer(out, t[0] + first);
  out += ' ';
  append_integer(out, t[1] + first);
  out += ' ';
  append_integer(out, t[2] + first);
  out += '\n';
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

  // Each point takes at most 3 * 24 characters and separators; each face at most 36.
  std::string out;
  out.reserve(64 + n_points * 76 + result.triangles.size() * 40);
  if (obj) {
    for (const Point3& p : model.points) {
      out += "v ";
      append_point(out, p);
    }
    for (const auto& t : result.triangles) {
      out += "f ";
      append_triangle(out, t, 1);
    }
  } else {
    out += "OFF\n";
    append_integer(out, static_cast<long long>(n_points));
    out += ' ';
    append_integer(out, static_cast<long long>(result.triangles.size()));
    out += " 0\n";
    for (const Point3& p : model.points) append_point(out, p);
    for (const auto& t : result.triangles) {
      out += "3 ";
      append_triangle(out, t, 0);
    }
  }
  write_file_atomic(path, out);
}

}  // namespace sdmesh
