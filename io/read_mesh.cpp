// read_mesh(): a triangle mesh (.obj, .off: io/read_obj.cpp, io/read_off.cpp) whose
// vertex i is the model's point i, each triangle given its patch, so that validate()
// can check a mesh that another program made (sdmesh check).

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

#include "io/mesh_reader.h"
#include "io/text_scanner.h"
#include "io/write_file_atomic.h"

namespace sdmesh {
namespace detail {

namespace {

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

}  // namespace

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

}  // namespace detail

MeshResult read_mesh(const std::string& path, const Model& model) {
  const std::string ext = detail::lowercase_extension(path);
  if (ext != ".obj" && ext != ".off") {
    throw InputError(path, 0, "unknown mesh format '" + ext + "' (expected .obj or .off)");
  }
  const std::string text = detail::read_file(path);
  detail::MeshReader reader(text, path, model);
  return ext == ".obj" ? reader.read_obj() : reader.read_off();
}

}  // namespace sdmesh