#pragma once
/// The triangle-mesh readers (sdmesh check): one file a format (io/read_obj.cpp,
/// io/read_off.cpp) over this shared state; read_mesh() (io/read_mesh.cpp) picks one
/// by extension. A mesh's vertex i must be the model's point i, bit for bit.
#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include <sdmesh/io.h>
#include <sdmesh/mesh.h>
#include <sdmesh/model.h>

#include "io/text_scanner.h"

namespace sdmesh::detail {

/// State shared by the two formats: the scanner, the model to match, the triangles read.
class MeshReader {
  using Triangle = std::array<std::uint32_t, 3>;

 public:
  MeshReader(const std::string& text, const std::string& path, const Model& model)
      : s_(text, path), model_(model) {}

  MeshResult read_obj();
  MeshResult read_off();

 private:
  // True when the next token exists and is on line (the statement goes on).
  bool on_line(long line) { return !s_.at_end() && s_.peek_line() == line; }
  // Fails unless the statement of line goes on; at the end of the file the
  // scanner's own message (naming the section) is clearer.
  void require_on_line(long line, const char* what, const std::string& problem) {
    if (s_.at_end()) s_.next(what);
    if (s_.peek_line() != line) s_.fail(line, problem);
  }
  // Skips what remains of line (ignored statements, colours).
  void skip_line(long line) {
    while (on_line(line)) s_.next("a token");
  }
  // Checks that file vertex `shown` (as the format numbers it) is model point i.
  void match_vertex(std::size_t i, std::size_t shown, const Point3& q, long line);
  [[noreturn]] void face_size_error(long line, std::size_t n) const;
  // Resolves one OBJ face corner (v, v/vt, v//vn, v/vt/vn) to a 0-based vertex.
  std::uint32_t obj_corner(std::string_view token);
  MeshResult finish();

  TextScanner s_;
  const Model& model_;
  std::size_t n_vertices_ = 0;  // vertices read so far
  std::vector<Triangle> triangles_;
};

}  // namespace sdmesh::detail
