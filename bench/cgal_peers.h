#pragma once
// The CGAL peers of bench_peers and bench_peer_once, on the very points of an sdmesh
// model: Advancing Front Surface Reconstruction (default parameters) for surfaces,
// the constrained Delaunay triangulation with every loop segment a constraint and
// the domain marked by nesting level (CGAL's polygon_triangulation example) for
// plane domains. Converting the points to CGAL's types is the callers' to leave
// outside their timing (plane_input(), points_3()).
#include <CGAL/Advancing_front_surface_reconstruction.h>
#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <array>
#include <cstdint>
#include <iterator>
#include <list>
#include <utility>
#include <vector>

#include <sdmesh/model.h>

#include "bench/bench_models.h"

namespace sdmesh::bench::peers {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;

// --- CGAL's advancing front surface reconstruction -------------------------

inline std::vector<Triangle> cgal_afsr(const std::vector<K::Point_3>& points) {
  std::vector<std::array<std::size_t, 3>> facets;
  CGAL::advancing_front_surface_reconstruction(points.begin(), points.end(), std::back_inserter(facets));
  std::vector<Triangle> out;
  out.reserve(facets.size());
  for (const auto& f : facets)
    out.push_back({static_cast<std::uint32_t>(f[0]), static_cast<std::uint32_t>(f[1]),
                   static_cast<std::uint32_t>(f[2])});
  return out;
}

// --- CGAL's constrained Delaunay triangulation with the domain marked --------

struct FaceInfo {
  int nesting_level = -1;
  bool in_domain() const { return nesting_level % 2 == 1; }
};
using Vb = CGAL::Triangulation_vertex_base_with_info_2<std::uint32_t, K>;
using Fbb = CGAL::Triangulation_face_base_with_info_2<FaceInfo, K>;
using Fb = CGAL::Constrained_triangulation_face_base_2<K, Fbb>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
using CDT = CGAL::Constrained_Delaunay_triangulation_2<K, Tds, CGAL::Exact_predicates_tag>;

// Flood fill from start over unconstrained edges, setting nesting level index;
// constrained edges met on the way go to border (CGAL's polygon_triangulation.cpp).
inline void mark_from(CDT& cdt, CDT::Face_handle start, int index, std::list<CDT::Edge>& border) {
  if (start->info().nesting_level != -1) return;
  std::list<CDT::Face_handle> queue{start};
  while (!queue.empty()) {
    CDT::Face_handle fh = queue.front();
    queue.pop_front();
    if (fh->info().nesting_level != -1) continue;
    fh->info().nesting_level = index;
    for (int i = 0; i < 3; ++i) {
      const CDT::Edge e(fh, i);
      CDT::Face_handle n = fh->neighbor(i);
      if (n->info().nesting_level != -1) continue;
      if (cdt.is_constrained(e))
        border.push_back(e);
      else
        queue.push_back(n);
    }
  }
}

inline void mark_domains(CDT& cdt) {
  std::list<CDT::Edge> border;
  mark_from(cdt, cdt.infinite_face(), 0, border);
  while (!border.empty()) {
    const CDT::Edge e = border.front();
    border.pop_front();
    CDT::Face_handle n = e.first->neighbor(e.second);
    if (n->info().nesting_level == -1) mark_from(cdt, n, e.first->info().nesting_level + 1, border);
  }
}

struct PlaneInput {
  std::vector<std::pair<K::Point_2, std::uint32_t>> points;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> segments;
};

inline std::vector<Triangle> cgal_cdt(const PlaneInput& in) {
  CDT cdt;
  cdt.insert(in.points.begin(), in.points.end());
  std::vector<CDT::Vertex_handle> vh(in.points.size());
  for (CDT::Vertex_handle v : cdt.finite_vertex_handles()) vh[v->info()] = v;
  for (const auto& [a, b] : in.segments) cdt.insert_constraint(vh[a], vh[b]);
  mark_domains(cdt);
  std::vector<Triangle> out;
  out.reserve(2 * in.points.size());
  for (CDT::Face_handle f : cdt.finite_face_handles())
    if (f->info().in_domain())
      out.push_back({f->vertex(0)->info(), f->vertex(1)->info(), f->vertex(2)->info()});
  return out;
}

/// The points and loop segments of a plane model, as cgal_cdt() takes them.
inline PlaneInput plane_input(const sdmesh::Model& model) {
  PlaneInput plane;
  for (std::uint32_t i = 0; i < model.n_points(); ++i)
    plane.points.emplace_back(K::Point_2(model.points[i].x, model.points[i].y), i);
  for (std::size_t p = 0; p < model.patches.size(); ++p)
    for (const auto& loop : sdmesh::patch_loops(model, p))
      for (std::size_t i = 0; i < loop.size(); ++i) plane.segments.emplace_back(loop[i], loop[(i + 1) % loop.size()]);
  return plane;
}

/// The points of a model, as cgal_afsr() takes them.
inline std::vector<K::Point_3> points_3(const sdmesh::Model& model) {
  std::vector<K::Point_3> out;
  out.reserve(model.points.size());
  for (const auto& p : model.points) out.emplace_back(p.x, p.y, p.z);
  return out;
}

}  // namespace sdmesh::bench::peers
