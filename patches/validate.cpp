#include <sdmesh/validate.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "core/predicates.h"
#include "core/vec3.h"
#include "patches/quality.h"

namespace sdmesh {
namespace detail {
namespace {

// cos 150 degrees: normals further apart than this across an edge are a fold.
constexpr double kFoldCos = -0.8660254037844386;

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
  return std::abs(area_mesh - area_domain) <= 1e-9 * scale;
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
  std::vector<std::pair<std::uint64_t, bool>> boundary;  // key(lo,hi), forward
  std::vector<long double> loop_area(model.patches.size(), 0);
  for (std::size_t p = 0; p < model.patches.size(); ++p) {
    for (const auto& loop : patch_loops(model, p)) {
      for (std::size_t i = 0; i < loop.size(); ++i) {
        const std::uint32_t a = loop[i], b = loop[(i + 1) % loop.size()];
        boundary.push_back({(std::uint64_t{std::min(a, b)} << 32) | std::max(a, b),
                            (a < b) != (flip[p] != 0)});
        loop_area[p] += (static_cast<long double>(P[a].x) * P[b].y -
                         static_cast<long double>(P[b].x) * P[a].y) / 2;
      }
    }
  }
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
  const auto uses = detail::sorted_edge_uses(tris);
  for (std::size_t i = 0; i < uses.size();) {
    std::size_t j = i;
    while (j < uses.size() && uses[j].lo == uses[i].lo && uses[j].hi == uses[i].hi) ++j;
    const EdgeUse& e = uses[i];
    const std::uint64_t key = (std::uint64_t{e.lo} << 32) | e.hi;
    auto bit = std::lower_bound(boundary.begin(), boundary.end(), std::make_pair(key, false));
    const bool on_boundary = bit != boundary.end() && bit->first == key;
    const std::string name = std::to_string(e.lo) + "-" + std::to_string(e.hi);
    ++n_edges;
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
    } else if (on_boundary) {
      // A seam between patches (or within one): a constraint, like a boundary
      // segment in the plane, so the Delaunay tests do not apply across it.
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
        if (dot(normal[t1], normal[t2]) < detail::kFoldCos) {
          ++rep.n_folds;
          note("edge " + name + ": its two triangles fold against each other");
        }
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
  std::size_t n_vertices = 0;
  for (char u : used) n_vertices += u ? 1 : 0;
  rep.euler_characteristic = static_cast<long>(n_vertices) - static_cast<long>(n_edges) +
                             static_cast<long>(tris.size());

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
