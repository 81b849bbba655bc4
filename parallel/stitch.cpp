// GCC 12 warns that OpenMesh's default-constructed VectorT (left uninitialised on
// purpose, PropertyT::push_back) may be used uninitialised; it is overwritten at once.
// The pragma must precede every include: the warning is reported inside <vector>.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include <sdmesh/openmesh.h>

#include <algorithm>
#include <memory>
#include <string>
#include <utility>

#include <tbb/parallel_for.h>

#include <sdmesh/error.h>

#include "parallel/orient.h"
#include "parallel/stitch.h"

namespace sdmesh {
namespace {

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

std::shared_ptr<TriMesh> build_in_bulk(const Model& model, const MeshResult& result) {
  const std::size_t P = model.patches.size(), T = result.triangles.size();
  if (result.triangle_patch.size() != T) return nullptr;
  // Faces grouped by patch (in result order), each patch's vertices numbered locally.
  std::vector<std::vector<std::uint32_t>> faces(P);
  for (std::uint32_t f = 0; f < T; ++f) {
    if (result.triangle_patch[f] >= P) return nullptr;
    faces[result.triangle_patch[f]].push_back(f);
  }
  std::vector<PatchTopology> topology(P);
  tbb::parallel_for(std::size_t{0}, P, [&](std::size_t p) {
    std::vector<std::uint32_t> global;
    global.reserve(3 * faces[p].size());
    for (auto f : faces[p])
      for (auto v : result.triangles[f]) global.push_back(v);
    std::sort(global.begin(), global.end());
    global.erase(std::unique(global.begin(), global.end()), global.end());
    std::vector<std::array<std::uint32_t, 3>> local(faces[p].size());
    for (std::size_t lf = 0; lf < faces[p].size(); ++lf)
      for (int k = 0; k < 3; ++k)
        local[lf][k] = static_cast<std::uint32_t>(
            std::lower_bound(global.begin(), global.end(), result.triangles[faces[p][lf]][k]) -
            global.begin());
    const bool alone = alone_on_critical_path(global.size(), model.n_points());
    topology[p] = patch_topology(local, std::move(global), model.points, {}, alone);
    topology[p].face_ids = std::move(faces[p]);
  });
  return assemble(model, result, topology, std::vector<char>(P, 0));
}

std::shared_ptr<TriMesh> build_trimesh(const Model& model, const MeshResult& result) {
  if (auto mesh = build_in_bulk(model, result)) return mesh;
  return build_by_add_face(model, result);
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

}  // namespace detail

TriMesh stitch(const Model& model, MeshResult& result, StitchReport* report,
               Orientation orientation) {
  check_result(model, result);
  std::vector<std::uint32_t> flipped = detail::orient_patches(model, result, orientation);
  if (report) report->flipped_patches = std::move(flipped);
  return std::move(*detail::build_trimesh(model, result));
}

}  // namespace sdmesh
