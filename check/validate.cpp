#include <sdmesh/validate.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "core/predicates.h"
#include "core/vec3.h"
#include "check/quality.h"
#include "check/self_intersection.h"
#include "core/tolerances.h"

namespace sdmesh {
namespace detail {
namespace {

// kFoldCos (a fold), kSharpCos (a sharp edge, reported), kAreaMatch:
// core/tolerances.h.

using Triangles = std::vector<std::array<std::uint32_t, 3>>;

/// Counts the edge-connected fans among triangles that share a corner v: two
/// are joined when they share an edge (v, w) and joins(w) allows it. Keeps its
/// scratch space between calls.
class FanCounter {
 public:
  template <class Joins>
  std::size_t count(std::uint32_t v, const std::uint32_t* around, std::size_t n, const Triangles& tris,
                    Joins&& joins) {
    parent_.resize(n);
    for (std::uint32_t i = 0; i < n; ++i) parent_[i] = i;
    spokes_.clear();
    for (std::uint32_t i = 0; i < n; ++i)
      for (std::uint32_t w : tris[around[i]])
        if (w != v) spokes_.push_back({w, i});
    std::sort(spokes_.begin(), spokes_.end());
    std::size_t fans = n;
    for (std::size_t k = 0; k + 1 < spokes_.size(); ++k) {
      if (spokes_[k].first != spokes_[k + 1].first || !joins(spokes_[k].first)) continue;
      const std::uint32_t a = find(spokes_[k].second), b = find(spokes_[k + 1].second);
      if (a != b) {
        parent_[a] = b;
        --fans;
      }
    }
    return fans;
  }

 private:
  std::uint32_t find(std::uint32_t i) {
    while (parent_[i] != i) i = parent_[i] = parent_[parent_[i]];
    return i;
  }
  std::vector<std::uint32_t> parent_;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> spokes_;  // (other corner, triangle)
};

/// How often one patch's loops run over one segment (1, or 2 for a seam within the patch).
struct PatchSegment {
  std::uint64_t key;  // lo << 32 | hi
  std::uint32_t patch;
  std::uint32_t uses;
  bool operator<(const PatchSegment& o) const { return key != o.key ? key < o.key : patch < o.patch; }
};

inline std::uint64_t edge_key(std::uint32_t a, std::uint32_t b) {
  return (std::uint64_t{std::min(a, b)} << 32) | std::max(a, b);
}

// One directed edge occurrence: (min, max) endpoints, the triangle, and whether
// it runs min -> max inside that triangle.
struct EdgeUse {
  std::uint32_t lo, hi, tri;
  bool forward;
  std::uint32_t opposite;
};

std::vector<EdgeUse> sorted_edge_uses(const std::vector<std::array<std::uint32_t, 3>>& tris) {
  std::vector<EdgeUse> uses;
  uses.reserve(tris.size() * 3);
  for (std::uint32_t t = 0; t < tris.size(); ++t) {
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t a = tris[t][k], b = tris[t][(k + 1) % 3], c = tris[t][(k + 2) % 3];
      uses.push_back({std::min(a, b), std::max(a, b), t, a < b, c});
    }
  }
  std::sort(uses.begin(), uses.end(), [](const EdgeUse& x, const EdgeUse& y) {
    return x.lo != y.lo ? x.lo < y.lo : (x.hi != y.hi ? x.hi < y.hi : x.tri < y.tri);
  });
  return uses;
}

}  // namespace

double min_angle_deg(const std::vector<Vec2>& P,
                     const std::vector<std::array<std::uint32_t, 3>>& tris) {
  double best = tris.empty() ? 0 : 180;
  for (const auto& t : tris) {
    for (int k = 0; k < 3; ++k) {
      const Vec2 &a = P[t[k]], &b = P[t[(k + 1) % 3]], &c = P[t[(k + 2) % 3]];
      const double ux = b.x - a.x, uy = b.y - a.y, vx = c.x - a.x, vy = c.y - a.y;
      const double ang = std::atan2(std::abs(ux * vy - uy * vx), ux * vx + uy * vy);
      best = std::min(best, ang * 180.0 / M_PI);
    }
  }
  return best;
}

// Whether point `opposite` lies strictly inside the circumcircle of triangle t,
// exactly; independent of t's orientation (incircle's sign flips with its turn).
bool breaks_local_delaunay(const std::vector<Vec2>& P, const std::array<std::uint32_t, 3>& t,
                           std::uint32_t opposite) {
  const int turn = orient2d(P[t[0]], P[t[1]], P[t[2]]);
  return turn != 0 && incircle(P[t[0]], P[t[1]], P[t[2]], P[opposite]) * turn > 0;
}

std::size_t count_delaunay_violations(const std::vector<Vec2>& P,
                                      const std::vector<std::array<std::uint32_t, 3>>& tris) {
  const auto uses = sorted_edge_uses(tris);
  std::size_t bad = 0;
  for (std::size_t i = 0; i + 1 < uses.size(); ++i) {
    const EdgeUse &x = uses[i], &y = uses[i + 1];
    if (x.lo != y.lo || x.hi != y.hi) continue;
    if (breaks_local_delaunay(P, tris[x.tri], y.opposite)) ++bad;
  }
  return bad;
}

}  // namespace detail

bool ValidationReport::area_matches() const {
  const double scale = std::max(std::abs(area_domain), std::abs(area_mesh));
  return std::abs(area_mesh - area_domain) <= detail::kAreaMatch * scale;
}

ValidationReport validate(const Model& model, const MeshResult& result) {
  using detail::EdgeUse;
  using detail::Vec2;
  using detail::Vec3;
  ValidationReport rep;
  auto note = [&](const std::string& m) {
    if (rep.messages.size() < 20) rep.messages.push_back(m);
  };
  const bool plane = is_plane(model);
  std::vector<Vec2> P(model.n_points());
  std::vector<Vec3> Q(model.n_points());
  for (std::size_t i = 0; i < P.size(); ++i) {
    const Point3& m = model.points[i];
    P[i] = {m.x, m.y};
    Q[i] = {m.x, m.y, m.z};
  }
  const auto& tris = result.triangles;

  rep.patch_min_angle_deg.assign(model.patches.size(), 0);
  rep.patch_delaunay_violations.assign(model.patches.size(), 0);
  auto patch_of = [&](std::uint32_t t) -> std::size_t {
    return t < result.triangle_patch.size() && result.triangle_patch[t] < model.patches.size()
               ? result.triangle_patch[t]
               : 0;
  };
  std::vector<char> used(model.n_points(), 0);
  for (std::size_t t = 0; t < tris.size(); ++t) {
    bool in_range = true;
    for (std::uint32_t v : tris[t]) {
      if (v >= model.n_points()) in_range = false;
      else used[v] = 1;
    }
    if (!in_range) {
      ++rep.n_nonmanifold_edges;
      note("triangle " + std::to_string(t) + " has a vertex out of range");
      return rep;
    }
  }
  for (std::size_t i = 0; i < used.size(); ++i) {
    if (!used[i]) {
      ++rep.n_lost_points;
      note("point " + std::to_string(i) + " is in no triangle");
    }
  }

  // Each patch's triangles run like its loops (counter-clockwise seen from its
  // normal), reversed for the patches mesh() or stitch() flipped to make the seams
  // agree: flip[p].
  std::vector<char> flip(model.patches.size(), 0);
  for (auto p : result.flipped_patches)
    if (p < flip.size()) flip[p] = 1;

  // Loop segments (directed as the patch's triangles must run them) and, in the
  // plane, each patch's signed loop area: its sign is the patch normal's (+z or -z).
  // Loop areas are taken relative to the patch's first loop point, so that a
  // domain far from the origin loses no digits to cancellation.
  std::vector<std::pair<std::uint64_t, bool>> boundary;  // key(lo,hi), forward
  std::vector<detail::PatchSegment> segments;             // per patch, with multiplicity
  std::vector<long double> loop_area(model.patches.size(), 0);
  for (std::size_t p = 0; p < model.patches.size(); ++p) {
    const auto loops = patch_loops(model, p);
    const Vec2 ref = loops.empty() || loops[0].empty() ? Vec2{} : P[loops[0][0]];
    for (const auto& loop : loops) {
      for (std::size_t i = 0; i < loop.size(); ++i) {
        const std::uint32_t a = loop[i], b = loop[(i + 1) % loop.size()];
        boundary.push_back({detail::edge_key(a, b), (a < b) != (flip[p] != 0)});
        segments.push_back({detail::edge_key(a, b), static_cast<std::uint32_t>(p), 1});
        const long double ax = P[a].x - ref.x, ay = P[a].y - ref.y;
        const long double bx = P[b].x - ref.x, by = P[b].y - ref.y;
        loop_area[p] += (ax * by - bx * ay) / 2;
      }
    }
  }
  // Constraints inside patches (embedded curves): edges the mesh must contain, with
  // a triangle on each side; no Delaunay test across them.
  std::vector<std::uint64_t> constraints;
  for (std::size_t p = 0; p < model.patches.size(); ++p)
    for (const auto& c : embedded_segments(model, p)) constraints.push_back(detail::edge_key(c[0], c[1]));
  std::sort(constraints.begin(), constraints.end());
  constraints.erase(std::unique(constraints.begin(), constraints.end()), constraints.end());
  std::vector<char> constraint_met(constraints.size(), 0);
  std::sort(segments.begin(), segments.end());
  {
    std::size_t n = 0;
    for (std::size_t k = 0; k < segments.size(); ++k) {
      if (n > 0 && segments[n - 1].key == segments[k].key && segments[n - 1].patch == segments[k].patch)
        ++segments[n - 1].uses;
      else
        segments[n++] = segments[k];
    }
    segments.resize(n);
  }
  // Patch p's loop segment over edge key, or nullptr when its loops never run there.
  auto find_segment = [&segments](std::uint64_t key, std::uint32_t p) -> const detail::PatchSegment* {
    const auto it = std::lower_bound(segments.begin(), segments.end(), detail::PatchSegment{key, p, 0});
    return it != segments.end() && it->key == key && it->patch == p ? &*it : nullptr;
  };
  std::vector<char> segment_used(segments.size(), 0);
  long double domain = 0;
  for (auto a : loop_area) domain += a < 0 ? -a : a;

  long double area = 0;
  if (plane) {
    for (std::size_t t = 0; t < tris.size(); ++t) {
      const Vec2 &a = P[tris[t][0]], &b = P[tris[t][1]], &c = P[tris[t][2]];
      const std::size_t p = patch_of(static_cast<std::uint32_t>(t));
      const int want = (p < loop_area.size() && loop_area[p] < 0) != (p < flip.size() && flip[p])
                           ? -1 : 1;
      if (detail::orient2d(a, b, c) * want <= 0) {
        ++rep.n_bad_orientation;
        note("triangle " + std::to_string(t) + (want > 0 ? " is not counter-clockwise"
                                                         : " is not clockwise (its patch's "
                                                           "normal is -z)"));
      }
      area += want * (static_cast<long double>(b.x - a.x) * (c.y - a.y) -
                      static_cast<long double>(b.y - a.y) * (c.x - a.x)) / 2;
    }
  }
  rep.area_mesh = static_cast<double>(area);
  rep.area_domain = plane ? static_cast<double>(domain) : 0;
  std::sort(boundary.begin(), boundary.end());

  // Surface geometry: unit normals, circumcentres and squared circumradii.
  std::vector<Vec3> normal(plane ? 0 : tris.size()), centre(plane ? 0 : tris.size());
  std::vector<double> radius2(plane ? 0 : tris.size());
  for (std::size_t t = 0; t < normal.size(); ++t) {
    const Vec3 &a = Q[tris[t][0]], &b = Q[tris[t][1]], &c = Q[tris[t][2]];
    if (!detail::plane_circumsphere(a, b, c, centre[t], radius2[t])) {
      ++rep.n_degenerate;
      note("triangle " + std::to_string(t) + " has zero area");
      continue;
    }
    normal[t] = normalized(cross(b - a, c - a));
  }
  auto strictly_inside = [&](std::uint32_t t, std::uint32_t v) {
    return detail::strictly_inside_sphere(Q[tris[t][0]], centre[t], radius2[t], Q[v]);
  };

  std::size_t n_edges = 0;
  std::vector<long> patch_edges(model.patches.size(), 0);
  std::vector<std::size_t> patch_edge_mismatch(model.patches.size(), 0);
  const auto uses = detail::sorted_edge_uses(tris);
  for (std::size_t i = 0; i < uses.size();) {
    std::size_t j = i;
    while (j < uses.size() && uses[j].lo == uses[i].lo && uses[j].hi == uses[i].hi) ++j;
    const EdgeUse& e = uses[i];
    const std::uint64_t key = (std::uint64_t{e.lo} << 32) | e.hi;
    auto bit = std::lower_bound(boundary.begin(), boundary.end(), std::make_pair(key, false));
    const bool on_boundary = bit != boundary.end() && bit->first == key;
    const auto cit = std::lower_bound(constraints.begin(), constraints.end(), key);
    const bool constraint = cit != constraints.end() && *cit == key;
    if (constraint && j - i == 2 && uses[i].forward != uses[i + 1].forward)
      constraint_met[static_cast<std::size_t>(cit - constraints.begin())] = 1;
    const std::string name = std::to_string(e.lo) + "-" + std::to_string(e.hi);
    ++n_edges;
    // Per patch: its edges, and whether each has the triangles of that patch its
    // loops call for (one on a loop segment, two inside or on a seam within it).
    for (std::size_t k = i; k < j && !model.patches.empty(); ++k) {
      const std::size_t p = patch_of(uses[k].tri);
      bool seen_before = false;
      for (std::size_t q = i; q < k && !seen_before; ++q) seen_before = patch_of(uses[q].tri) == p;
      if (seen_before) continue;
      std::size_t c = 0;
      for (std::size_t q = k; q < j; ++q) c += patch_of(uses[q].tri) == p ? 1 : 0;
      ++patch_edges[p];
      const detail::PatchSegment* seg = find_segment(key, static_cast<std::uint32_t>(p));
      if (seg) segment_used[static_cast<std::size_t>(seg - segments.data())] = 1;
      if (c != (seg && seg->uses == 1 ? 1u : 2u)) ++patch_edge_mismatch[p];
    }
    if (j - i == 1) ++rep.n_free_edges;
    if (j - i > 2 || (j - i == 2 && uses[i].forward == uses[i + 1].forward)) {
      ++rep.n_nonmanifold_edges;
      note("edge " + name + " is used " + std::to_string(j - i) + " times or twice the same way");
    } else if (j - i == 1) {
      // A free edge must be a loop segment used by one loop, in its direction.
      const bool seam = on_boundary && bit + 1 != boundary.end() && (bit + 1)->first == key;
      if (!on_boundary || seam || bit->second != e.forward) {
        ++rep.n_open_interior_edges;
        note("edge " + name + " has one triangle but is not a loop segment in that direction");
      }
    } else if (on_boundary || constraint) {
      // A seam between patches (or within one), or a curve embedded in a patch: a
      // constraint, like a boundary segment in the plane, so the Delaunay tests do
      // not apply across it.
    } else if (plane) {
      if (detail::breaks_local_delaunay(P, tris[uses[i].tri], uses[i + 1].opposite)) {
        ++rep.n_delaunay_violations;
        if (!model.patches.empty()) ++rep.patch_delaunay_violations[patch_of(uses[i].tri)];
        note("edge " + name + " is not locally Delaunay");
      }
    } else if (!normal.empty()) {
      const std::uint32_t t1 = uses[i].tri, t2 = uses[i + 1].tri;
      if (radius2[t1] > 0 && radius2[t2] > 0) {
        // A fold: the two triangles lie nearly on top of each other (normals more
        // than 150 degrees apart). A sharp apex with few neighbours (a CAD cone's
        // tip) legitimately bends its facets by up to about 140 degrees.
        const double cos_normals = dot(normal[t1], normal[t2]);
        if (cos_normals < detail::kFoldCos) {
          ++rep.n_folds;
          note("edge " + name + ": its two triangles fold against each other");
        }
        if (cos_normals < detail::kSharpCos) ++rep.n_sharp_edges;
        if (strictly_inside(t1, uses[i + 1].opposite) && strictly_inside(t2, uses[i].opposite)) {
          ++rep.n_delaunay_violations;
          if (!model.patches.empty()) ++rep.patch_delaunay_violations[patch_of(t1)];
          note("edge " + name + " breaks Definition 4 d)");
        }
      }
    }
    i = j;
  }
  // Every loop segment must be an edge.
  for (std::size_t k = 0; k < boundary.size(); ++k) {
    const std::uint64_t key = boundary[k].first;
    const std::uint32_t lo = static_cast<std::uint32_t>(key >> 32), hi = static_cast<std::uint32_t>(key);
    auto it = std::lower_bound(uses.begin(), uses.end(), std::make_pair(lo, hi),
                               [](const EdgeUse& u, const std::pair<std::uint32_t, std::uint32_t>& q) {
                                 return u.lo != q.first ? u.lo < q.first : u.hi < q.second;
                               });
    if (it == uses.end() || it->lo != lo || it->hi != hi) {
      ++rep.n_missing_boundary;
      note("loop segment " + std::to_string(lo) + "-" + std::to_string(hi) + " is not an edge");
    }
  }
  for (std::size_t k = 0; k < constraints.size(); ++k) {
    if (constraint_met[k]) continue;
    ++rep.n_missing_constraints;
    note("embedded segment " + std::to_string(constraints[k] >> 32) + "-" +
         std::to_string(constraints[k] & 0xffffffffu) + " is not an edge with a triangle on each side");
  }
  std::size_t n_vertices = 0;
  for (char u : used) n_vertices += u ? 1 : 0;
  rep.euler_characteristic = static_cast<long>(n_vertices) - static_cast<long>(n_edges) +
                             static_cast<long>(tris.size());

  // The triangles around each vertex (all patches): one fan each.
  std::vector<std::uint32_t> first_around(model.n_points() + 1, 0), around(3 * tris.size());
  for (const auto& t : tris)
    for (std::uint32_t v : t) ++first_around[v + 1];
  for (std::size_t v = 1; v < first_around.size(); ++v) first_around[v] += first_around[v - 1];
  {
    std::vector<std::uint32_t> fill(first_around.begin(), first_around.end() - 1);
    for (std::uint32_t t = 0; t < tris.size(); ++t)
      for (std::uint32_t v : tris[t]) around[fill[v]++] = t;
  }
  detail::FanCounter fans;
  std::vector<char> patch_bad_vertex(model.patches.size(), 0);
  std::vector<long> patch_vertices(model.patches.size(), 0);
  std::vector<std::size_t> patches_here;
  for (std::uint32_t v = 0; v < model.n_points(); ++v) {
    const std::uint32_t* begin = around.data() + first_around[v];
    const std::size_t n = first_around[v + 1] - first_around[v];
    if (n == 0) continue;
    patches_here.clear();
    for (std::size_t k = 0; k < n && !model.patches.empty(); ++k) patches_here.push_back(patch_of(begin[k]));
    std::sort(patches_here.begin(), patches_here.end());
    patches_here.erase(std::unique(patches_here.begin(), patches_here.end()), patches_here.end());
    for (std::size_t p : patches_here) ++patch_vertices[p];
    const std::size_t n_fans = fans.count(v, begin, n, tris, [](std::uint32_t) { return true; });
    if (n_fans > 1) {
      ++rep.n_nonmanifold_vertices;
      for (std::size_t p : patches_here) patch_bad_vertex[p] = 1;
      note("vertex " + std::to_string(v) + " has " + std::to_string(n_fans) + " fans of triangles");
    }
  }

  // Each patch's Euler characteristic against its loops: 2 - 2g - L. A curve the
  // patch runs both ways (a seam within it) is cut open first, as its loops draw
  // the patch: each of its edges counts twice, each of its vertices once per fan
  // of the patch's triangles left when those edges no longer join them.
  if (!model.patches.empty()) {
    std::vector<long> patch_faces(model.patches.size(), 0);
    for (std::uint32_t t = 0; t < tris.size(); ++t) ++patch_faces[patch_of(t)];
    std::vector<std::pair<std::uint32_t, std::uint32_t>> seam_vertices;  // (vertex, patch)
    for (const auto& seg : segments) {
      if (seg.uses < 2) continue;
      patch_edges[seg.patch] += 1;
      seam_vertices.push_back({static_cast<std::uint32_t>(seg.key >> 32), seg.patch});
      seam_vertices.push_back({static_cast<std::uint32_t>(seg.key), seg.patch});
    }
    std::sort(seam_vertices.begin(), seam_vertices.end());
    seam_vertices.erase(std::unique(seam_vertices.begin(), seam_vertices.end()), seam_vertices.end());
    std::vector<std::uint32_t> in_patch;
    for (const auto& [v, p] : seam_vertices) {
      in_patch.clear();
      for (std::uint32_t k = first_around[v]; k < first_around[v + 1]; ++k)
        if (patch_of(around[k]) == p) in_patch.push_back(around[k]);
      if (in_patch.empty()) continue;
      const std::uint32_t pv = v, pp = p;
      const std::size_t whole = fans.count(v, in_patch.data(), in_patch.size(), tris, [](std::uint32_t) { return true; });
      const std::size_t cut = fans.count(v, in_patch.data(), in_patch.size(), tris, [&](std::uint32_t w) {
        const detail::PatchSegment* seg = find_segment(detail::edge_key(pv, w), pp);
        return !(seg && seg->uses >= 2);
      });
      patch_vertices[p] += static_cast<long>(cut) - static_cast<long>(whole);
    }
    for (std::size_t k = 0; k < segments.size(); ++k)
      if (!segment_used[k]) ++patch_edge_mismatch[segments[k].patch];  // a loop segment of none of its triangles
    rep.patch_euler_characteristic.assign(model.patches.size(), 0);
    rep.patch_genus.assign(model.patches.size(), -1);
    for (std::size_t p = 0; p < model.patches.size(); ++p) {
      const long chi = patch_vertices[p] - patch_edges[p] + patch_faces[p];
      const long gap = 2 - static_cast<long>(model.patches[p].loops.size()) - chi;  // 2g
      rep.patch_euler_characteristic[p] = chi;
      if (gap == 0) {
        rep.patch_genus[p] = 0;
      } else if (gap > 0 && gap % 2 == 0 && patch_edge_mismatch[p] == 0 && !patch_bad_vertex[p]) {
        rep.patch_genus[p] = static_cast<int>(gap / 2);
        ++rep.n_patches_with_genus;
      } else {
        ++rep.n_bad_euler;
        note("patch " + std::to_string(p) + ": Euler characteristic " + std::to_string(chi) + " with " +
             std::to_string(model.patches[p].loops.size()) + " loop(s) matches no genus");
      }
    }
  }

  // Interior points belong to their own patch's triangles only.
  for (std::uint32_t t = 0; t < tris.size(); ++t) {
    const std::uint32_t p = t < result.triangle_patch.size() ? result.triangle_patch[t] : 0;
    for (std::uint32_t v : tris[t]) {
      if (v < model.owner.size() && model.owner[v] >= 0 && static_cast<std::uint32_t>(model.owner[v]) != p) {
        ++rep.n_foreign_triangles;
        note("triangle " + std::to_string(t) + " of patch " + std::to_string(p) + " has point " +
             std::to_string(v) + " of patch " + std::to_string(model.owner[v]));
        break;
      }
    }
  }

  // No two triangles meet where they should not.
  const detail::SelfIntersections crossings = detail::find_self_intersections(Q, tris, plane);
  rep.n_intersections = crossings.n_pairs;
  for (const auto& pair : crossings.examples)
    note("triangles " + std::to_string(pair[0]) + " and " + std::to_string(pair[1]) + " meet where they should not");

  // Angles: smallest overall and per patch, and the 1st percentile.
  std::vector<double> angles;
  angles.reserve(3 * tris.size());
  rep.min_angle_deg = tris.empty() ? 0 : 180;
  for (double& m : rep.patch_min_angle_deg) m = 180;
  for (std::uint32_t t = 0; t < tris.size(); ++t) {
    for (int k = 0; k < 3; ++k) {
      const Vec3 &a = Q[tris[t][k]], &b = Q[tris[t][(k + 1) % 3]], &c = Q[tris[t][(k + 2) % 3]];
      const Vec3 u = b - a, v = c - a;
      const double ang = std::atan2(norm(cross(u, v)), dot(u, v)) * 180.0 / M_PI;
      angles.push_back(ang);
      rep.min_angle_deg = std::min(rep.min_angle_deg, ang);
      if (!model.patches.empty())
        rep.patch_min_angle_deg[patch_of(t)] = std::min(rep.patch_min_angle_deg[patch_of(t)], ang);
    }
  }
  std::vector<char> has_triangles(model.patches.size(), 0);
  for (std::uint32_t t = 0; t < tris.size() && !has_triangles.empty(); ++t) has_triangles[patch_of(t)] = 1;
  for (std::size_t p = 0; p < model.patches.size(); ++p)
    if (!has_triangles[p]) rep.patch_min_angle_deg[p] = 0;
  if (!angles.empty()) {
    auto nth = angles.begin() + static_cast<std::ptrdiff_t>(angles.size() / 100);
    std::nth_element(angles.begin(), nth, angles.end());
    rep.angle_p01_deg = *nth;
  }
  return rep;
}

std::vector<std::uint32_t> infer_flipped_patches(const Model& model, const MeshResult& result) {
  struct Segment {
    std::uint64_t key;  // lo << 32 | hi
    std::uint32_t patch;
    bool forward;       // the loop runs lo -> hi
    bool operator<(const Segment& o) const {
      return key != o.key ? key < o.key : patch < o.patch;
    }
  };
  std::vector<Segment> segs;
  for (std::uint32_t p = 0; p < model.patches.size(); ++p) {
    for (const auto& loop : patch_loops(model, p)) {
      for (std::size_t i = 0; i < loop.size(); ++i) {
        const std::uint32_t a = loop[i], b = loop[(i + 1) % loop.size()];
        segs.push_back({(std::uint64_t{std::min(a, b)} << 32) | std::max(a, b), p, a < b});
      }
    }
  }
  std::sort(segs.begin(), segs.end());
  std::vector<long> votes(model.patches.size(), 0);  // > 0: with the loops
  for (std::size_t t = 0; t < result.triangles.size() && t < result.triangle_patch.size(); ++t) {
    const std::uint32_t p = result.triangle_patch[t];
    if (p >= votes.size()) continue;
    const auto& tri = result.triangles[t];
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t a = tri[k], b = tri[(k + 1) % 3];
      const Segment probe{(std::uint64_t{std::min(a, b)} << 32) | std::max(a, b), p, false};
      for (auto it = std::lower_bound(segs.begin(), segs.end(), probe);
           it != segs.end() && it->key == probe.key && it->patch == p; ++it)
        votes[p] += it->forward == (a < b) ? 1 : -1;
    }
  }
  std::vector<std::uint32_t> flipped;
  for (std::uint32_t p = 0; p < votes.size(); ++p)
    if (votes[p] < 0) flipped.push_back(p);
  return flipped;
}

}  // namespace sdmesh
