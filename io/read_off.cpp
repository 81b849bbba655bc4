// .off meshes: the header, the counts, the vertices, then "3 a b c" faces.
#include <string>
#include <string_view>

#include "io/mesh_reader.h"

namespace sdmesh::detail {

MeshResult MeshReader::read_off() {
  if (s_.at_end()) s_.fail(1, "empty file; expected the header 'OFF'");
  const std::string_view header = s_.next("the header 'OFF'");
  if (header != "OFF") {
    const bool variant = header.size() > 3 && header.substr(header.size() - 3) == "OFF";
    s_.fail(variant ? "unsupported OFF variant " + TextScanner::quote(header) +
                          " (this reader reads plain OFF)"
                    : "expected the header 'OFF', found " + TextScanner::quote(header));
  }
  const long long nv = s_.read_integer("the vertex count");
  const long counts_line = s_.line();
  const long long nf = s_.read_integer("the face count");
  if (on_line(s_.line())) s_.read_integer("the edge count");  // optional and unused
  if (nv < 0 || nf < 0) s_.fail(counts_line, "the vertex and face counts must not be negative");
  if (static_cast<unsigned long long>(nv) != model_.n_points()) {
    s_.fail(counts_line, "the file declares " + std::to_string(nv) +
                             " vertices, but the model has " +
                             std::to_string(model_.n_points()) + " points");
  }

  s_.set_section("vertices", model_.n_points());
  for (std::size_t i = 0; i < model_.n_points(); ++i) {
    s_.set_records_read(i);
    Point3 q;
    q.x = s_.read_double("a coordinate");
    const long line = s_.line();
    require_on_line(line, "a coordinate", "a vertex needs 3 coordinates x y z");
    q.y = s_.read_double("a coordinate");
    require_on_line(line, "a coordinate", "a vertex needs 3 coordinates x y z");
    q.z = s_.read_double("a coordinate");
    if (on_line(line)) {
      s_.fail(line, "vertex " + std::to_string(i) +
                        " has more than 3 coordinates (this reader reads plain OFF)");
    }
    match_vertex(i, i, q, line);
  }
  n_vertices_ = model_.n_points();

  const std::size_t n_faces = static_cast<std::size_t>(nf);

  s_.set_section("faces", n_faces);
  // A face is at least 4 tokens: reserve no more than the rest of the file can
  // hold, so an absurd count ends in "unexpected end of file", not in bad_alloc.
  triangles_.reserve(std::min(n_faces, s_.max_remaining_tokens() / 4));
  for (std::size_t f = 0; f < n_faces; ++f) {
    s_.set_records_read(f);
    const long long k = s_.read_integer("a face vertex count");
    const long line = s_.line();
    if (k != 3) {
      if (k < 0) s_.fail(line, "face vertex count " + std::to_string(k) + " is negative");
      face_size_error(line, static_cast<std::size_t>(k));
    }
    Triangle t{};
    for (std::uint32_t& v : t) {
      require_on_line(line, "a vertex index", "face lists fewer than its 3 vertex indices");
      const long long i = s_.read_integer("a vertex index");
      if (i < 0 || static_cast<unsigned long long>(i) >= model_.n_points()) {
        s_.fail("vertex index " + std::to_string(i) + " is out of range (" +
                std::to_string(model_.n_points()) + " vertices)");
      }
      v = static_cast<std::uint32_t>(i);
    }
    // An optional colour follows.
    while (on_line(line)) s_.read_double("a colour component");
    triangles_.push_back(t);
  }
  s_.clear_section();
  if (!s_.at_end()) {
    s_.fail(s_.peek_line(), "unexpected text " + TextScanner::quote(s_.peek()) +
                                " after the last face (the header declares " +
                                std::to_string(n_faces) + " faces)");
  }
  return finish();
}

}  // namespace sdmesh::detail
