// Wavefront .obj meshes: "v" and "f" statements (v, v/vt, v//vn, v/vt/vn corners,
// negative indices from the end); other statements are skipped.
#include <charconv>
#include <string>
#include <string_view>

#include "io/mesh_reader.h"

namespace sdmesh::detail {

std::uint32_t MeshReader::obj_corner(std::string_view token) {
  const char* b = token.data();
  const char* e = b + token.size();
  long long v = 0;
  auto r = std::from_chars(b, e, v, 10);
  bool well_formed = r.ec == std::errc() && r.ptr != b;
  // Texture and normal references are checked for syntax only.
  for (int part = 0; well_formed && part < 2 && r.ptr != e; ++part) {
    if (*r.ptr != '/') {
      well_formed = false;
      break;
    }
    const char* start = r.ptr + 1;
    long long ignored = 0;
    r = std::from_chars(start, e, ignored, 10);
    if (r.ptr == start) {
      r.ptr = start;  // empty: v//vn, or a trailing slash
      r.ec = std::errc();
    }
    if (r.ec != std::errc()) well_formed = false;
  }
  if (!well_formed || r.ptr != e) {
    s_.fail("expected a vertex index (v, v/vt, v//vn or v/vt/vn), found " + TextScanner::quote(token));
  }
  const std::size_t n = model_.n_points();
  if (v == 0) {
    s_.fail("vertex index 0 is not valid (OBJ indices start at 1; negative ones count back "
            "from the last vertex)");
  }
  if (v > 0) {
    if (static_cast<unsigned long long>(v) > n) {
      s_.fail("vertex index " + std::to_string(v) + " is out of range (the model has " +
              std::to_string(n) + " points)");
    }
    return static_cast<std::uint32_t>(v - 1);
  }
  if (static_cast<unsigned long long>(-(v + 1)) >= n_vertices_) {
    s_.fail("relative vertex index " + std::to_string(v) + " is out of range (" +
            std::to_string(n_vertices_) + " vertices so far)");
  }
  return static_cast<std::uint32_t>(static_cast<long long>(n_vertices_) + v);
}

MeshResult MeshReader::read_obj() {
  while (!s_.at_end()) {
    const std::string_view keyword = s_.next("an OBJ statement");
    const long line = s_.line();
    if (keyword == "v") {
      Point3 q;
      double* const coords[3] = {&q.x, &q.y, &q.z};
      for (double* c : coords) {
        require_on_line(line, "a coordinate", "a vertex needs 3 coordinates x y z");
        *c = s_.read_double("a coordinate");
      }
      // An optional w or r g b follows; they do not move the point.
      while (on_line(line)) s_.read_double("a number");
      match_vertex(n_vertices_, n_vertices_ + 1, q, line);
      ++n_vertices_;
    } else if (keyword == "f") {
      Triangle t{};
      std::size_t k = 0;
      for (; on_line(line); ++k) {
        const std::string_view corner = s_.next("a vertex index");
        if (k < 3) t[k] = obj_corner(corner);
      }
      if (k != 3) face_size_error(line, k);
      triangles_.push_back(t);
    } else if (keyword == "vn" || keyword == "vt" || keyword == "vp" || keyword == "o" ||
               keyword == "g" || keyword == "s" || keyword == "usemtl" || keyword == "mtllib") {
      skip_line(line);
    } else {
      s_.fail("unknown OBJ statement " + TextScanner::quote(keyword) +
              " (expected v, f, vt, vn, vp, o, g, s, usemtl or mtllib)");
    }
  }
  if (n_vertices_ != model_.n_points()) {
    s_.fail(s_.peek_line(), "the file has " + std::to_string(n_vertices_) +
                                " vertices, but the model has " +
                                std::to_string(model_.n_points()) + " points");
  }
  return finish();
}

}  // namespace sdmesh::detail
