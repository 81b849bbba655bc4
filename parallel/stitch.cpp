// GCC 12 warns that OpenMesh's default-constructed VectorT (left uninitialised on
// purpose, PropertyT::push_back) may be used uninitialised; it is overwritten at once.
// The pragma must precede every include: the warning is reported inside <vector>.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include <sdmesh/openmesh.h>

#include <algorithm>
#include <atomic>
#include <iterator>
#include <memory>
#include <string>
#include <unordered_map>
#include <utility>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <sdmesh/error.h>

#include "core/huge_pages.h"
#include "parallel/stitch.h"

namespace sdmesh {
namespace {

// A seam constraint: patches p and q meet across edge lo-hi; `same` when both
// run the edge in the same direction, so exactly one of them must be flipped.
struct Seam {
  std::uint32_t p, q, lo, hi;
  bool same;
};

void check_result(const Model& model, const MeshResult& result) {
  if (result.triangle_patch.size() != result.triangles.size())
    throw InputError(model.source.file, 0,
                     "mesh result has " + std::to_string(result.triangles.size()) +
                         " triangles but " + std::to_string(result.triangle_patch.size()) +
                         " triangle patches");
  for (std::size_t t = 0; t < result.triangles.size(); ++t) {
    if (result.triangle_patch[t] >= model.patches.size())
      throw InputError(model.source.file, 0,
                       "triangle " + std::to_string(t) + " names patch " +
                           std::to_string(result.triangle_patch[t]) + " of " +
                           std::to_string(model.patches.size()));
    for (auto v : result.triangles[t]) {
      if (v >= model.n_points())
        throw InputError(model.source.file, 0,
                         "triangle " + std::to_string(t) + " names point " + std::to_string(v) +
                             " of " + std::to_string(model.n_points()));
    }
  }
}

// Every seam use. A seam is a loop segment of two patches, so only edges between
// two curve points (owner -1) can be one: those alone are hashed, and each later
// use of such an edge by another patch is tied to its first use. O(T) time,
// hashing O(boundary edges).
std::vector<Seam> find_seams(const Model& model, const MeshResult& result) {
  struct FirstUse {
    std::uint32_t patch;
    bool forward;  // runs lo -> hi
  };
  std::unordered_map<std::uint64_t, FirstUse> first;
  std::size_t n_curve_points = 0;
  for (int o : model.owner) n_curve_points += o == -1 ? 1 : 0;
  first.reserve(2 * n_curve_points);
  auto on_curve = [&](std::uint32_t v) { return v < model.owner.size() && model.owner[v] == -1; };
  std::vector<Seam> seams;
  for (std::size_t t = 0; t < result.triangles.size(); ++t) {
    const auto& tri = result.triangles[t];
    const std::uint32_t patch = result.triangle_patch[t];
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t a = tri[k], b = tri[(k + 1) % 3];
      if (!on_curve(a) || !on_curve(b)) continue;
      const std::uint32_t lo = std::min(a, b), hi = std::max(a, b);
      const std::uint64_t key = (std::uint64_t{lo} << 32) | hi;
      const auto [it, inserted] = first.try_emplace(key, FirstUse{patch, a < b});
      if (inserted || it->second.patch == patch) continue;
      seams.push_back({it->second.patch, patch, lo, hi, it->second.forward == (a < b)});
    }
  }
  return seams;
}

// Both directions of every seam as adjacency in CSR form, sorted by (patch,
// neighbour, discovery order) with two stable counting sorts: O(S + P).
struct Adjacency {
  std::vector<std::size_t> start;  // per patch, into `to`
  std::vector<Seam> to;            // to[i].p = this patch, to[i].q = neighbour
};

Adjacency build_adjacency(const std::vector<Seam>& seams, std::size_t n_patches) {
  std::vector<Seam> both;
  both.reserve(seams.size() * 2);
  for (const auto& s : seams) {
    both.push_back(s);
    both.push_back({s.q, s.p, s.lo, s.hi, s.same});
  }
  auto counting_sort = [n_patches](const std::vector<Seam>& in, bool by_p,
                                   std::vector<std::size_t>* start_out) {
    std::vector<std::size_t> start(n_patches + 1, 0);
    for (const auto& s : in) ++start[(by_p ? s.p : s.q) + 1];
    for (std::size_t i = 0; i < n_patches; ++i) start[i + 1] += start[i];
    std::vector<std::size_t> next(start.begin(), start.end() - 1);
    std::vector<Seam> out(in.size());
    for (const auto& s : in) out[next[by_p ? s.p : s.q]++] = s;
    if (start_out) *start_out = std::move(start);
    return out;
  };
  Adjacency adj;
  adj.to = counting_sort(counting_sort(both, false, nullptr), true, &adj.start);
  return adj;
}

// Chooses the flipped patches: BFS over the patch graph (patches and neighbours in
// index order), two colours per component, the colour with fewer triangles flipped.
std::vector<char> orient(const Model& model, const MeshResult& result) {
  const std::size_t n_patches = model.patches.size();
  const Adjacency adj = build_adjacency(find_seams(model, result), n_patches);
  std::vector<std::size_t> n_tris(n_patches, 0);
  for (auto p : result.triangle_patch) ++n_tris[p];

  std::vector<signed char> colour(n_patches, -1);
  std::vector<char> flip(n_patches, 0);
  std::vector<std::uint32_t> component;
  for (std::uint32_t root = 0; root < n_patches; ++root) {
    if (colour[root] >= 0) continue;
    component.assign(1, root);
    colour[root] = 0;
    std::size_t count[2] = {n_tris[root], 0};
    // Invariant: component[0, head) have had every seam checked against colour.
    for (std::size_t head = 0; head < component.size(); ++head) {
      const std::uint32_t p = component[head];
      for (std::size_t i = adj.start[p]; i < adj.start[p + 1]; ++i) {
        const Seam& s = adj.to[i];
        const signed char want = static_cast<signed char>(colour[p] ^ (s.same ? 1 : 0));
        if (colour[s.q] < 0) {
          colour[s.q] = want;
          count[want] += n_tris[s.q];
          component.push_back(s.q);
        } else if (colour[s.q] != want) {
          throw InputError(model.source.file, 0,
                           "the patches cannot be oriented consistently (a Moebius-like patch "
                           "graph): patches " +
                               std::to_string(p) + " and " + std::to_string(s.q) +
                               " across seam " + std::to_string(s.lo) + "-" +
                               std::to_string(s.hi));
        }
      }
    }
    // Flip the colour with fewer triangles; on a tie the root's colour (0) stays.
    const signed char flipped = count[0] < count[1] ? 0 : 1;
    for (auto p : component) flip[p] = colour[p] == flipped;
  }
  return flip;
}

// Why OpenMesh would refuse face (a b c), checked before add_face so that the
// library's own error stream stays silent; empty when the face fits.
// With check_edges false, only the cheap tests (no find_halfedge).
std::string refusal(const TriMesh& mesh, const std::array<TriMesh::VertexHandle, 3>& v,
                    bool check_edges = true) {
  if (v[0] == v[1] || v[1] == v[2] || v[0] == v[2]) return "a vertex is repeated";
  for (int k = 0; k < 3; ++k) {
    if (!mesh.is_boundary(v[k]))
      return "vertex " + std::to_string(v[k].idx()) +
             " is already surrounded by faces (non-manifold vertex)";
    if (!check_edges) continue;
    const auto h = mesh.find_halfedge(v[k], v[(k + 1) % 3]);
    if (h.is_valid() && !mesh.is_boundary(h))
      return "edge " + std::to_string(v[k].idx()) + "-" + std::to_string(v[(k + 1) % 3].idx()) +
             " is already used in this direction (complex edge: a third face or an orientation "
             "clash)";
  }
  return {};
}

}  // namespace

namespace detail {

std::vector<std::uint32_t> orient_patches(const Model& model, MeshResult& result) {
  const std::vector<char> flip = orient(model, result);
  for (std::size_t t = 0; t < result.triangles.size(); ++t) {
    if (flip[result.triangle_patch[t]]) std::swap(result.triangles[t][1], result.triangles[t][2]);
  }
  std::vector<std::uint32_t> flipped;
  for (std::uint32_t p = 0; p < flip.size(); ++p) {
    if (flip[p]) flipped.push_back(p);
  }
  return flipped;
}

namespace {

// The vertices and the two properties, before any face.
std::shared_ptr<TriMesh> new_trimesh(const Model& model, std::size_t n_faces,
                                     OpenMesh::FPropHandleT<int>& patch_tag) {
  auto owned = std::make_shared<TriMesh>();
  TriMesh& mesh = *owned;
  mesh.reserve(model.n_points(), n_faces * 3 / 2 + model.n_points(), n_faces);
  OpenMesh::VPropHandleT<bool> curve_point;
  mesh.add_property(curve_point, "curve_point");
  mesh.add_property(patch_tag, "patch_tag");
  for (std::size_t i = 0; i < model.n_points(); ++i) {
    const Point3& P = model.points[i];
    const auto vh = mesh.add_vertex(TriMesh::Point(P.x, P.y, P.z));
    mesh.property(curve_point, vh) = i < model.owner.size() && model.owner[i] == -1;
  }
  return owned;
}

}  // namespace

// Face by face through OpenMesh's add_face: the authority on what it refuses, used
// when the bulk construction below finds the faces are not a manifold.
std::shared_ptr<TriMesh> build_by_add_face(const Model& model, const MeshResult& result) {
  OpenMesh::FPropHandleT<int> patch_tag;
  auto owned = new_trimesh(model, result.triangles.size(), patch_tag);
  TriMesh& mesh = *owned;
  for (std::size_t t = 0; t < result.triangles.size(); ++t) {
    const auto& tri = result.triangles[t];
    const std::uint32_t p = result.triangle_patch[t];
    const std::array<TriMesh::VertexHandle, 3> v = {
        TriMesh::VertexHandle(static_cast<int>(tri[0])),
        TriMesh::VertexHandle(static_cast<int>(tri[1])),
        TriMesh::VertexHandle(static_cast<int>(tri[2]))};
    // The cheap checks first (Debian's OpenMesh asserts on a repeated vertex); a
    // complex edge OpenMesh detects itself, refusing without changing the mesh, so
    // the reason is worked out afterwards, for the message.
    std::string why = refusal(mesh, v, /*check_edges=*/false);
    TriMesh::FaceHandle fh;
    if (why.empty()) {
      fh = mesh.add_face(v[0], v[1], v[2]);
      if (!fh.is_valid()) {
        why = refusal(mesh, v);
        if (why.empty()) why = "OpenMesh could not link it into the faces around its vertices";
      }
    }
    if (!why.empty())
      throw MeshError(static_cast<int>(p), "OpenMesh refused face " + std::to_string(t) + " (" +
                                               std::to_string(tri[0]) + " " +
                                               std::to_string(tri[1]) + " " +
                                               std::to_string(tri[2]) + ") of patch " +
                                               std::to_string(p) + ": " + why);
    mesh.property(patch_tag, fh) = model.patches[p].tag;
  }
  mesh.request_face_normals();
  mesh.update_face_normals();
  return owned;
}

// The half-edge structure written directly (OpenMesh's low-level ArrayKernel
// calls), in O(T * degree): corners grouped by their start vertex (with their end
// vertex beside them, so a vertex's corners are one contiguous scan) find their
// twins; edges are numbered in face order (deterministic); the arrays are sized
// once; boundary half-edges are chained through the one boundary half-edge leaving
// each boundary vertex. Returns null when the faces are not an oriented 2-manifold
// (a repeated vertex, a directed edge used twice, a vertex with two boundary gaps or
// two fans): the caller then asks add_face, which names the face it refuses.
std::shared_ptr<TriMesh> build_in_bulk(const Model& model, const MeshResult& result) {
  const auto& tris = result.triangles;
  const std::size_t n = model.n_points(), T = tris.size();
  const std::uint32_t C = static_cast<std::uint32_t>(3 * T);
  constexpr std::uint32_t kNo = ~std::uint32_t{0};
  constexpr std::size_t kGrain = 1 << 14;
  auto from_of = [&](std::uint32_t c) { return tris[c / 3][c % 3]; };
  auto to_of = [&](std::uint32_t c) { return tris[c / 3][(c % 3 + 1) % 3]; };
  // Corners (half-edges of faces) c = 3 f + k run tris[f][k] -> tris[f][k + 1],
  // grouped by start vertex (CSR), each with its end beside it. Sequential: the
  // counting sort keeps corner order within a vertex (deterministic).
  struct Corner {
    std::uint32_t c, to;
  };
  std::vector<std::uint32_t> start(n + 1, 0);
  for (const auto& t : tris) {
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) return nullptr;
    for (auto v : t) ++start[v + 1];
  }
  for (std::size_t v = 0; v < n; ++v) start[v + 1] += start[v];
  // The big scratch arrays on huge pages: first touches (page faults) are much of
  // what stitching costs.
  std::vector<Corner> out;
  detail::assign_huge(out, C, Corner{0, 0});
  {
    std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
    for (std::uint32_t c = 0; c < C; ++c) out[fill[from_of(c)]++] = {c, to_of(c)};
  }
  // Twins (each corner finds its own: no two tasks write one slot), and no
  // directed edge twice. Parallel over vertices.
  std::vector<std::uint32_t> twin;
  detail::assign_huge(twin, C, kNo);
  std::atomic<bool> bad{false};
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, kGrain), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t a = r.begin(); a != r.end(); ++a) {
      for (std::uint32_t i = start[a]; i < start[a + 1]; ++i) {
        const std::uint32_t b = out[i].to;
        for (std::uint32_t j = i + 1; j < start[a + 1]; ++j)
          if (out[j].to == b) bad.store(true, std::memory_order_relaxed);  // complex edge
        for (std::uint32_t j = start[b]; j < start[b + 1]; ++j) {
          if (out[j].to == a) {
            twin[out[i].c] = out[j].c;
            break;
          }
        }
      }
    }
  });
  if (bad.load()) return nullptr;
  std::vector<std::uint32_t> first_corner(n, kNo);  // the lowest corner leaving v
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, kGrain), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t v = r.begin(); v != r.end(); ++v) {
      std::uint32_t lowest = kNo;
      for (std::uint32_t i = start[v]; i < start[v + 1]; ++i) lowest = std::min(lowest, out[i].c);
      first_corner[v] = lowest;
    }
  });
  out.clear();
  out.shrink_to_fit();
  // Edge numbers in corner order: the corner that opens an edge (no twin, or the
  // lower of the two) owns half-edge 2e, its twin (or the boundary) 2e + 1.
  std::vector<std::uint32_t> halfedge;
  detail::assign_huge(halfedge, C, kNo);
  std::uint32_t n_edges = 0;
  for (std::uint32_t c = 0; c < C; ++c) {
    if (twin[c] != kNo && twin[c] < c) continue;
    halfedge[c] = 2 * n_edges;
    if (twin[c] != kNo) halfedge[twin[c]] = 2 * n_edges + 1;
    ++n_edges;
  }
  // Boundary half-edges: the opposites of corners without a twin, each leaving the
  // corner's end vertex; at most one may leave a vertex.
  std::vector<std::uint32_t> boundary_out(n, kNo);
  for (std::uint32_t c = 0; c < C; ++c) {
    if (twin[c] != kNo) continue;
    std::uint32_t& slot = boundary_out[to_of(c)];
    if (slot != kNo) return nullptr;  // two boundary gaps at this vertex
    slot = halfedge[c] ^ 1;
  }
  for (std::uint32_t c = 0; c < C; ++c)
    if (twin[c] == kNo && boundary_out[from_of(c)] == kNo) return nullptr;  // boundary breaks off

  OpenMesh::FPropHandleT<int> patch_tag;
  OpenMesh::VPropHandleT<bool> curve_point;
  auto owned = std::make_shared<TriMesh>();
  TriMesh& mesh = *owned;
  mesh.resize(n, n_edges, T);
  mesh.add_property(curve_point, "curve_point");
  mesh.add_property(patch_tag, "patch_tag");
  mesh.request_face_normals();
  using VH = TriMesh::VertexHandle;
  using HH = TriMesh::HalfedgeHandle;
  using FH = TriMesh::FaceHandle;
  auto H = [](std::uint32_t h) { return HH(static_cast<int>(h)); };
  // Every write below goes to the element of one corner, face or vertex (a
  // half-edge is the next of exactly one other), so the loops run in parallel.
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, kGrain), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t i = r.begin(); i != r.end(); ++i) {
      const Point3& P = model.points[i];
      const VH vh(static_cast<int>(i));
      mesh.set_point(vh, TriMesh::Point(P.x, P.y, P.z));
      mesh.property(curve_point, vh) = i < model.owner.size() && model.owner[i] == -1;
    }
  });
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, T, kGrain), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t f = r.begin(); f != r.end(); ++f) {
      const FH fh(static_cast<int>(f));
      const auto& t = tris[f];
      mesh.set_halfedge_handle(fh, H(halfedge[3 * f]));
      for (std::uint32_t k = 0; k < 3; ++k) {
        const std::uint32_t c = static_cast<std::uint32_t>(3 * f + k), h = halfedge[c];
        mesh.set_vertex_handle(H(h), VH(static_cast<int>(t[(k + 1) % 3])));
        mesh.set_face_handle(H(h), fh);
        mesh.set_next_halfedge_handle(H(h), H(halfedge[3 * f + (k + 1) % 3]));
        if (twin[c] == kNo) {
          // The boundary half-edge opposite runs to(c) -> from(c), then on from there.
          mesh.set_vertex_handle(H(h ^ 1), VH(static_cast<int>(t[k])));
          mesh.set_next_halfedge_handle(H(h ^ 1), H(boundary_out[t[k]]));
        }
      }
      mesh.property(patch_tag, fh) = model.patches[result.triangle_patch[f]].tag;
      // Unit face normal (a zero vector for a degenerate face).
      const Point3 &a = model.points[t[0]], &b = model.points[t[1]], &c = model.points[t[2]];
      const double ux = b.x - a.x, uy = b.y - a.y, uz = b.z - a.z;
      const double vx = c.x - a.x, vy = c.y - a.y, vz = c.z - a.z;
      TriMesh::Normal nrm(uy * vz - uz * vy, uz * vx - ux * vz, ux * vy - uy * vx);
      const double len = nrm.norm();
      if (len > 0) nrm /= len;
      mesh.set_normal(fh, nrm);
    }
  });
  // Vertex half-edges (a boundary vertex's is its boundary half-edge), and one fan
  // per vertex: turning around v from its half-edge meets every face at v.
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, kGrain), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t v = r.begin(); v != r.end(); ++v) {
      const std::uint32_t degree = start[v + 1] - start[v];
      if (degree == 0) continue;  // isolated: no half-edge
      const HH h0 = boundary_out[v] != kNo ? H(boundary_out[v]) : H(halfedge[first_corner[v]]);
      mesh.set_halfedge_handle(VH(static_cast<int>(v)), h0);
      std::uint32_t seen = 0;
      HH h = h0;
      do {
        if (mesh.face_handle(h).is_valid()) ++seen;
        h = mesh.next_halfedge_handle(mesh.opposite_halfedge_handle(h));
      } while (h != h0 && seen <= degree);
      if (seen != degree) bad.store(true, std::memory_order_relaxed);  // two fans at v
    }
  });
  if (bad.load()) return nullptr;
  return owned;
}

std::shared_ptr<TriMesh> build_trimesh(const Model& model, const MeshResult& result) {
  if (auto mesh = build_in_bulk(model, result)) return mesh;
  return build_by_add_face(model, result);
}

}  // namespace detail

TriMesh stitch(const Model& model, MeshResult& result, StitchReport* report) {
  check_result(model, result);
  std::vector<std::uint32_t> flipped = detail::orient_patches(model, result);
  // Patches flipped before (by mesh()) and now again are back to their loops' way.
  std::vector<std::uint32_t> net;
  std::set_symmetric_difference(result.flipped_patches.begin(), result.flipped_patches.end(),
                                flipped.begin(), flipped.end(), std::back_inserter(net));
  result.flipped_patches = std::move(net);
  if (report) report->flipped_patches = std::move(flipped);
  return std::move(*detail::build_trimesh(model, result));
}

}  // namespace sdmesh
