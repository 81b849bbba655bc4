// Readers for triangle meshes (.obj, .off) whose vertex i is the model's point i,
// so that validate() can check a mesh that another program made (sdmesh check).

#include <algorithm>
#include <array>
#include <charconv>
#include <cstdint>
#include <numeric>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <sdmesh/error.h>
#include <sdmesh/io.h>

#include "io/read_file.h"

#include "io/text_scanner.h"
#include "io/write_file_atomic.h"

namespace sdmesh {

namespace {

using detail::TextScanner;
using Triangle = std::array<std::uint32_t, 3>;

constexpr std::uint32_t kNoPatch = UINT32_MAX;

// "(x, y, z)" in shortest round-trip form, so that differing doubles look different.
std::string point_text(const Point3& p) {
  std::string s = "(";
  for (const double v : {p.x, p.y, p.z}) {
    char buf[32];
    s.append(buf, std::to_chars(buf, buf + sizeof buf, v).ptr);
    s += ", ";
  }
  s.resize(s.size() - 2);
  return s + ")";
}

/// State shared by the two formats: the scanner, the model to match, the triangles read.
class MeshReader {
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

void MeshReader::match_vertex(std::size_t i, std::size_t shown, const Point3& q, long line) {
  const std::size_t n = model_.n_points();
  if (i >= n) {
    s_.fail(line, "vertex " + std::to_string(shown) + " is beyond the model's " +
                      std::to_string(n) + " points");
  }
  const Point3& p = model_.points[i];
  // Exact: the writers use shortest round-trip text, so a faithful mesh reads back bit for bit.
  if (q.x != p.x || q.y != p.y || q.z != p.z) {
    s_.fail(line, "vertex " + std::to_string(shown) + " is at " + point_text(q) +
                      ", but point " + std::to_string(i) + " of the model is at " + point_text(p));
  }
}

void MeshReader::face_size_error(long line, std::size_t n) const {
  if (n > 3) {
    s_.fail(line, "face has " + std::to_string(n) + " vertices; only triangles are checked");
  }
  s_.fail(line, "face has " + std::to_string(n) + " vertices; a face needs 3");
}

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

// A disjoint-set forest over triangles (union by size, path halving).
class TriangleSets {
 public:
  explicit TriangleSets(std::size_t n) : parent_(n), size_(n, 1) {
    std::iota(parent_.begin(), parent_.end(), std::uint32_t{0});
  }
  std::uint32_t find(std::uint32_t t) {
    while (parent_[t] != t) t = parent_[t] = parent_[parent_[t]];
    return t;
  }
  void unite(std::uint32_t a, std::uint32_t b) {
    a = find(a);
    b = find(b);
    if (a == b) return;
    if (size_[a] < size_[b]) std::swap(a, b);
    parent_[b] = a;
    size_[a] += size_[b];
  }

 private:
  std::vector<std::uint32_t> parent_, size_;
};

std::uint64_t edge_key(std::uint32_t a, std::uint32_t b) { return (std::uint64_t{a} << 32) | b; }

// Per triangle, the patch it belongs to: the owner of one of its interior points;
// else the patch that uses one of its edges, in the triangle's direction, as a loop
// segment (the patch lies left of its loops); else the one patch that uses one of its
// edges the other way (a patch flipped by stitching); else the patch of a triangle reached
// across edges that are no loop segment; else 0. Exact for a valid mesh.
std::vector<std::uint32_t> assign_patches(const Model& model, const std::vector<Triangle>& tris) {
  std::vector<std::uint32_t> patch(tris.size(), 0);
  if (model.patches.size() <= 1) return patch;

  std::vector<std::pair<std::uint64_t, std::uint32_t>> segments;  // directed key, patch
  for (std::size_t p = 0; p < model.patches.size(); ++p) {
    for (const auto& loop : patch_loops(model, p)) {
      for (std::size_t i = 0; i < loop.size(); ++i) {
        segments.push_back({edge_key(loop[i], loop[(i + 1) % loop.size()]),
                            static_cast<std::uint32_t>(p)});
      }
    }
  }
  std::sort(segments.begin(), segments.end());
  const auto segment_patch = [&segments](std::uint32_t a, std::uint32_t b) {
    const auto it = std::lower_bound(segments.begin(), segments.end(),
                                     std::make_pair(edge_key(a, b), std::uint32_t{0}));
    return it != segments.end() && it->first == edge_key(a, b) ? it->second : kNoPatch;
  };

  const auto sole_reversed_patch = [&segments](std::uint32_t a, std::uint32_t b) {
    const auto it = std::lower_bound(segments.begin(), segments.end(),
                                     std::make_pair(edge_key(b, a), std::uint32_t{0}));
    if (it == segments.end() || it->first != edge_key(b, a)) return kNoPatch;
    if (it + 1 != segments.end() && (it + 1)->first == edge_key(b, a)) return kNoPatch;  // two
    return it->second;
  };

  bool unresolved = false;
  for (std::size_t t = 0; t < tris.size(); ++t) {
    std::uint32_t p = kNoPatch;
    for (const std::uint32_t v : tris[t]) {
      if (model.owner[v] >= 0) {
        p = static_cast<std::uint32_t>(model.owner[v]);
        break;
      }
    }
    for (int k = 0; k < 3 && p == kNoPatch; ++k) p = segment_patch(tris[t][k], tris[t][(k + 1) % 3]);
    // A patch flipped to agree with its neighbours runs its loops backwards: an edge
    // that only one patch uses, the other way, names that patch too.
    for (int k = 0; k < 3 && p == kNoPatch; ++k) p = sole_reversed_patch(tris[t][k], tris[t][(k + 1) % 3]);
    patch[t] = p;
    unresolved = unresolved || p == kNoPatch;
  }
  if (!unresolved) return patch;

  // Triangles joined by an edge that is no loop segment lie in the same patch.
  std::vector<std::pair<std::uint64_t, std::uint32_t>> uses;  // undirected key, triangle
  uses.reserve(3 * tris.size());
  for (std::uint32_t t = 0; t < tris.size(); ++t) {
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t a = tris[t][k], b = tris[t][(k + 1) % 3];
      uses.push_back({edge_key(std::min(a, b), std::max(a, b)), t});
    }
  }
  std::sort(uses.begin(), uses.end());
  TriangleSets sets(tris.size());
  for (std::size_t i = 0; i + 1 < uses.size(); ++i) {
    if (uses[i].first != uses[i + 1].first) continue;
    const auto a = static_cast<std::uint32_t>(uses[i].first >> 32);
    const auto b = static_cast<std::uint32_t>(uses[i].first);
    if (segment_patch(a, b) == kNoPatch && segment_patch(b, a) == kNoPatch) {
      sets.unite(uses[i].second, uses[i + 1].second);
    }
  }
  std::vector<std::uint32_t> set_patch(tris.size(), kNoPatch);
  for (std::uint32_t t = 0; t < tris.size(); ++t) {
    std::uint32_t& sp = set_patch[sets.find(t)];
    if (sp == kNoPatch && patch[t] != kNoPatch) sp = patch[t];
  }
  for (std::uint32_t t = 0; t < tris.size(); ++t) {
    if (patch[t] == kNoPatch) {
      const std::uint32_t sp = set_patch[sets.find(t)];
      patch[t] = sp == kNoPatch ? 0 : sp;
    }
  }
  return patch;
}

MeshResult MeshReader::finish() {
  MeshResult result;
  result.triangle_patch = assign_patches(model_, triangles_);
  result.triangles = std::move(triangles_);
  result.patches.resize(model_.patches.size());
  for (const std::uint32_t p : result.triangle_patch) {
    if (p < result.patches.size()) ++result.patches[p].n_triangles;
  }
  const auto interior = interior_points(model_);
  for (std::size_t p = 0; p < result.patches.size(); ++p) {
    std::size_t n = interior[p].size();
    for (const auto& loop : patch_loops(model_, p)) n += loop.size();
    result.patches[p].n_points = n;
  }
  return result;
}

}  // namespace

MeshResult read_mesh(const std::string& path, const Model& model) {
  const std::string ext = detail::lowercase_extension(path);
  if (ext != ".obj" && ext != ".off") {
    throw InputError(path, 0, "unknown mesh format '" + ext + "' (expected .obj or .off)");
  }
  const std::string text = detail::read_file(path);
  MeshReader reader(text, path, model);
  return ext == ".obj" ? reader.read_obj() : reader.read_off();
}

}  // namespace sdmesh
