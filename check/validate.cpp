#include <sdmesh/validate.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include <tbb/enumerable_thread_specific.h>

#include "core/predicates.h"
#include "core/vec3.h"
#include "check/blocks.h"
#include "check/projection_certificate.h"
#include "check/quality.h"
#include "check/self_intersection.h"
#include "core/tolerances.h"

namespace sdmesh {
namespace detail {
namespace {

template <class T>
using BigVector = std::vector<T>;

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
    if (n <= 32) return count_few(v, around, n, tris, joins);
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
  // The same count for a few triangles: every pair compared (no sort), the fans
  // grown as bit sets. Two triangles with two corners w != v in common (a spoke
  // listed twice, or v twice in one) are joined where one shared w joins.
  template <class Joins>
  std::size_t count_few(std::uint32_t v, const std::uint32_t* around, std::size_t n, const Triangles& tris,
                        Joins&& joins) {
    std::uint32_t other[32][3], joined[32];
    std::size_t n_other[32];
    for (std::size_t i = 0; i < n; ++i) {
      n_other[i] = 0;
      for (std::uint32_t w : tris[around[i]])
        if (w != v) other[i][n_other[i]++] = w;
      joined[i] = std::uint32_t{1} << i;
    }
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = i + 1; j < n; ++j) {
        bool join = false;
        for (std::size_t a = 0; a < n_other[i] && !join; ++a)
          for (std::size_t b = 0; b < n_other[j] && !join; ++b)
            join = other[i][a] == other[j][b] && joins(other[i][a]);
        if (join) {
          joined[i] |= std::uint32_t{1} << j;
          joined[j] |= std::uint32_t{1} << i;
        }
      }
    std::size_t fans = 0;
    std::uint32_t left = n == 32 ? ~std::uint32_t{0} : (std::uint32_t{1} << n) - 1;
    while (left) {
      ++fans;
      std::uint32_t fan = left & (~left + 1), grown = 0;
      while (fan != grown) {
        grown = fan;
        for (std::uint32_t bits = fan; bits; bits &= bits - 1) fan |= joined[__builtin_ctz(bits)];
      }
      left &= ~fan;
    }
    return fans;
  }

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

/// The angle in degrees (0 to 180) whose cotangent is cot (+-infinity: 0 or 180).
double cot_degrees(double cot) { return std::atan2(1.0, cot) * 180.0 / M_PI; }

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
  const int turn = orient2d_inline(P[t[0]], P[t[1]], P[t[2]]);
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

ValidationReport validate(const Model& model, const MeshResult& result) { return validate(model, result, {}); }

// The passes, each over fixed blocks whose findings are merged in block order
// (check/blocks.h), so that every count and message is what one thread going
// through the items in order finds:
//  1. triangles: vertices in range, each vertex's number of triangles;
//  2. triangles: orientation (plane), circumspheres and degeneracy (surface),
//     foreign points, angles; each vertex's triangles (relaxed atomic places);
//  3. vertices: lost points, the fans around the vertex, and every edge whose lower
//     end it is (its triangles are among the vertex's): manifold, oriented, loop
//     segments and constraints present, Delaunay, folds; per patch its edges and
//     vertices;
//  4. unless the projection proof holds (check/projection_certificate.h: every
//     triangle turning one way in pass 2, the edges as pass 3 counts them, the free
//     curves checked in between), the triangle pairs that meet
//     (check/self_intersection.cpp; those sharing a corner in pass 3 when the proof
//     was off from pass 2, else in a pass of their own after it failed);
// and on one thread what is small or order-bound: the loops, the plane's areas
// (long double sums in triangle order), loop segments and constraints missing,
// the seams within patches, each patch's Euler characteristic, the 1st percentile.
ValidationReport validate(const Model& model, const MeshResult& result, const ValidateOptions& options) {
  using detail::BigVector;
  using detail::EdgeUse;
  using detail::for_blocks;
  using detail::n_blocks;
  using detail::Notes;
  using detail::Vec2;
  using detail::Vec3;
  constexpr std::size_t kTriangleBlock = 1 << 14, kVertexBlock = 1 << 13;
  ValidationReport rep;
  const bool plane = is_plane(model);
  const std::size_t n_points = model.n_points(), n_patches = model.patches.size();
  const auto& tris = result.triangles;
  const std::size_t n_tris = tris.size();
  const bool has_patches = n_patches > 0;
  rep.patch_min_angle_deg.assign(n_patches, 0);
  rep.patch_delaunay_violations.assign(n_patches, 0);
  auto patch_of = [&](std::uint32_t t) -> std::size_t {
    return t < result.triangle_patch.size() && result.triangle_patch[t] < n_patches ? result.triangle_patch[t] : 0;
  };
  // Progress: 1 unit a triangle in passes 1 to 3, about 3 in pass 4.
  detail::WorkTicker ticker(&options.progress, 6.0 * static_cast<double>(n_tris));

  // Pass 1. degree[v]: then where v's triangles start in `around`, then the next free place.
  std::unique_ptr<std::atomic<std::uint32_t>[]> degree(new std::atomic<std::uint32_t>[n_points + 1]());
  {
    std::vector<std::size_t> first_bad(n_blocks(n_tris, kTriangleBlock), n_tris);
    for_blocks(n_tris, kTriangleBlock, [&](std::size_t blk, std::size_t begin, std::size_t end) {
      for (std::size_t t = begin; t < end; ++t) {
        if (tris[t][0] >= n_points || tris[t][1] >= n_points || tris[t][2] >= n_points) {
          first_bad[blk] = t;
          return;
        }
        for (std::uint32_t v : tris[t]) degree[v].fetch_add(1, std::memory_order_relaxed);
      }
      ticker.add(end - begin);
    });
    for (std::size_t t : first_bad) {
      if (t == n_tris) continue;
      ++rep.n_nonmanifold_edges;
      rep.messages.push_back("triangle " + std::to_string(t) + " has a vertex out of range");
      return rep;
    }
  }
  BigVector<std::uint32_t> first_around(n_points + 1, 0), around(3 * n_tris);
  for (std::size_t v = 0; v < n_points; ++v) {
    first_around[v + 1] = first_around[v] + degree[v].load(std::memory_order_relaxed);
    degree[v].store(first_around[v], std::memory_order_relaxed);
  }

  // The points in 3D, and in the plane for a plane model.
  std::vector<Vec2> P(plane ? n_points : 0);
  BigVector<Vec3> Q(n_points);
  for_blocks(n_points, kVertexBlock, [&](std::size_t, std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) {
      const Point3& m = model.points[i];
      if (plane) P[i] = {m.x, m.y};
      Q[i] = {m.x, m.y, m.z};
    }
  });

  // The coordinate plane that may prove the mesh meets itself nowhere
  // (check/projection_certificate.h): (x, y) for a plane model.
  detail::AxisProjection proj = plane ? detail::AxisProjection{0, 1} : detail::dominant_projection(Q.data(), tris);

  // Each patch's triangles run like its loops (counter-clockwise seen from its
  // normal), reversed for the patches mesh() or stitch() flipped to make the seams
  // agree: flip[p].
  std::vector<char> flip(n_patches, 0);
  for (auto p : result.flipped_patches)
    if (p < flip.size()) flip[p] = 1;

  // Loop segments (directed as the patch's triangles must run them) and, in the
  // plane, each patch's signed loop area: its sign is the patch normal's (+z or -z).
  // Loop areas are taken relative to the patch's first loop point, so that a
  // domain far from the origin loses no digits to cancellation.
  std::vector<std::pair<std::uint64_t, bool>> boundary;  // key(lo,hi), forward
  std::vector<detail::PatchSegment> segments;             // per patch, with multiplicity
  std::vector<long double> loop_area(n_patches, 0);
  for (std::size_t p = 0; p < n_patches; ++p) {
    const auto loops = patch_loops(model, p);
    const Vec3 ref = loops.empty() || loops[0].empty() ? Vec3{} : Q[loops[0][0]];
    for (const auto& loop : loops) {
      for (std::size_t i = 0; i < loop.size(); ++i) {
        const std::uint32_t a = loop[i], b = loop[(i + 1) % loop.size()];
        boundary.push_back({detail::edge_key(a, b), (a < b) != (flip[p] != 0)});
        segments.push_back({detail::edge_key(a, b), static_cast<std::uint32_t>(p), 1});
        const long double ax = Q[a].x - ref.x, ay = Q[a].y - ref.y;
        const long double bx = Q[b].x - ref.x, by = Q[b].y - ref.y;
        loop_area[p] += (ax * by - bx * ay) / 2;
      }
    }
  }
  // Constraints inside patches (embedded curves): edges the mesh must contain, with
  // a triangle on each side; no Delaunay test across them.
  std::vector<std::uint64_t> constraints;
  for (std::size_t p = 0; p < n_patches; ++p)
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
  // Written by the one block that owns the segment's (or constraint's) edge.
  std::vector<char> segment_used(segments.size(), 0);
  long double domain = 0;
  for (auto a : loop_area) domain += a < 0 ? -a : a;
  std::sort(boundary.begin(), boundary.end());
  std::vector<char> boundary_met(boundary.size(), 0);
  std::vector<char> on_loop(n_points, 0), on_constraint(n_points, 0);
  for (const auto& b : boundary) on_loop[b.first >> 32] = on_loop[b.first & 0xffffffffu] = 1;
  for (std::uint64_t c : constraints) on_constraint[c >> 32] = on_constraint[c & 0xffffffffu] = 1;
  // Which way patch p's triangles must turn in the plane (its loops' sign, flipped).
  auto plane_turn = [&](std::size_t p) {
    return (p < loop_area.size() && loop_area[p] < 0) != (p < flip.size() && flip[p]) ? -1 : 1;
  };

  long double area = 0;
  if (plane) {
    for (std::size_t t = 0; t < n_tris; ++t) {
      const Vec2 &a = P[tris[t][0]], &b = P[tris[t][1]], &c = P[tris[t][2]];
      area += plane_turn(patch_of(static_cast<std::uint32_t>(t))) *
              (static_cast<long double>(b.x - a.x) * (c.y - a.y) - static_cast<long double>(b.y - a.y) * (c.x - a.x)) /
              2;
    }
  }
  rep.area_mesh = static_cast<double>(area);
  rep.area_domain = plane ? static_cast<double>(domain) : 0;

  // Per-patch sums, one set a thread (integer sums and minima: the same in any order).
  struct PatchTally {
    std::vector<long> faces, edges, vertices;
    std::vector<std::size_t> edge_mismatch, delaunay;
    std::vector<char> bad_vertex;
    std::vector<double> max_cot;  // of the smallest angle (cot_degrees())
    explicit PatchTally(std::size_t n)
        : faces(n, 0), edges(n, 0), vertices(n, 0), edge_mismatch(n, 0), delaunay(n, 0), bad_vertex(n, 0),
          max_cot(n, -INFINITY) {}
  };
  tbb::enumerable_thread_specific<PatchTally> tallies([n_patches] { return PatchTally(n_patches); });

  // Pass 2.
  // Each corner's angle as its cotangent (a float: the 1st percentile needs no more);
  // the smallest angles as the largest cotangents, in degrees at the end.
  BigVector<float> corner_cot(3 * n_tris);
  BigVector<char> degenerate(n_tris, 0);  // is_degenerate_triangle(): left out of the pair tests
  struct TriangleFindings {
    std::size_t bad_orientation = 0, degenerate = 0, foreign = 0;
    std::size_t turns_ccw = 0, turns_cw = 0;  // in proj
    double max_cot = -INFINITY;  // of the smallest angle
    Notes orientation_notes, degenerate_notes, foreign_notes;
  };
  std::vector<TriangleFindings> tri_found(n_blocks(n_tris, kTriangleBlock));
  for_blocks(n_tris, kTriangleBlock, [&](std::size_t blk, std::size_t begin, std::size_t end) {
    TriangleFindings& f = tri_found[blk];
    PatchTally& tally = tallies.local();
    for (std::size_t t = begin; t < end; ++t) {
      const auto tri = tris[t];
      for (std::uint32_t v : tri) around[degree[v].fetch_add(1, std::memory_order_relaxed)] = static_cast<std::uint32_t>(t);
      const std::size_t p = patch_of(static_cast<std::uint32_t>(t));
      const int turn = detail::orient2d_inline(proj(Q[tri[0]]), proj(Q[tri[1]]), proj(Q[tri[2]]));
      // A triangle that turns in one projection is not collinear (exactly).
      degenerate[t] = turn == 0 && detail::is_degenerate_triangle(Q[tri[0]], Q[tri[1]], Q[tri[2]]) ? 1 : 0;
      f.turns_ccw += turn > 0 ? 1 : 0;
      f.turns_cw += turn < 0 ? 1 : 0;
      if (plane) {
        const int want = plane_turn(p);
        if (turn * want <= 0) {  // proj is (x, y): turn is orient2d of P
          ++f.bad_orientation;
          if (f.orientation_notes.wants())
            f.orientation_notes.add("triangle " + std::to_string(t) +
                                    (want > 0 ? " is not counter-clockwise"
                                              : " is not clockwise (its patch's normal is -z)"));
        }
      }
      // Interior points belong to their own patch's triangles only.
      const std::uint32_t own = t < result.triangle_patch.size() ? result.triangle_patch[t] : 0;
      for (std::uint32_t v : tri) {
        if (v < model.owner.size() && model.owner[v] >= 0 && static_cast<std::uint32_t>(model.owner[v]) != own) {
          ++f.foreign;
          if (f.foreign_notes.wants())
            f.foreign_notes.add("triangle " + std::to_string(t) + " of patch " + std::to_string(own) + " has point " +
                                std::to_string(v) + " of patch " + std::to_string(model.owner[v]));
          break;
        }
      }
      double largest_cot = -INFINITY;
      for (int k = 0; k < 3; ++k) {
        const Vec3 &a = Q[tri[k]], &b = Q[tri[(k + 1) % 3]], &c = Q[tri[(k + 2) % 3]];
        const Vec3 u = b - a, v = c - a, n = cross(u, v);
        const double n2 = dot(n, n);
        // Zero area (plane_circumsphere()'s test: the same cross product at corner 0).
        if (k == 0 && !plane && !(n2 > 0)) {
          ++f.degenerate;
          if (f.degenerate_notes.wants()) f.degenerate_notes.add("triangle " + std::to_string(t) + " has zero area");
        }
        const double sine = std::sqrt(n2), cosine = dot(u, v);
        const double cot = sine > 0 ? cosine / sine : cosine >= 0 ? INFINITY : -INFINITY;
        corner_cot[3 * t + k] = static_cast<float>(cot);
        largest_cot = std::max(largest_cot, cot);
      }
      f.max_cot = std::max(f.max_cot, largest_cot);
      if (has_patches) tally.max_cot[p] = std::max(tally.max_cot[p], largest_cot);
      if (has_patches) ++tally.faces[p];
    }
    ticker.add(end - begin);
  });
  std::unique_ptr<std::atomic<std::uint32_t>[]>().swap(degree);
  // The projection proves the mesh meets itself nowhere if every triangle turns one
  // way in it, pass 3 finds every edge used once or twice opposite ways, and pass
  // 4b the free curves as they must be; until then no pair of triangles is tested. Otherwise pass 4's grid comes
  // now, before pass 3 tests the pairs of triangles that share a corner.
  std::size_t n_ccw = 0, n_cw = 0;
  for (const TriangleFindings& f : tri_found) {
    n_ccw += f.turns_ccw;
    n_cw += f.turns_cw;
  }
  const bool certify = n_tris > 0 && (n_ccw == n_tris || n_cw == n_tris);
  if (n_cw == n_tris) proj = proj.mirrored();
  std::optional<detail::TriangleGrid> grid;
  if (certify) ticker.set_total(3.0 * static_cast<double>(n_tris));
  else grid.emplace(Q.data(), tris, degenerate.data(), &ticker);
  // A surface triangle's unit normal, circumcentre (relative to its first corner)
  // and squared circumradius (0: degenerate), made where pass 3 needs them.
  struct Sphere {
    Vec3 normal, centre;
    double radius2 = 0;
  };
  auto sphere_of = [&](std::uint32_t t) {
    Sphere g;
    const Vec3 &a = Q[tris[t][0]], &b = Q[tris[t][1]], &c = Q[tris[t][2]];
    if (detail::plane_circumsphere(a, b, c, g.centre, g.radius2)) g.normal = normalized(cross(b - a, c - a));
    else g.radius2 = 0;
    return g;
  };

  // Pass 3: per vertex v, its fans, and the edges (v, w), w >= v, in (w, triangle)
  // order: the edges in (lo, hi) order over the blocks.
  struct VertexFindings {
    std::size_t lost = 0, vertices = 0, edges = 0, free_edges = 0, nonmanifold_edges = 0, open_interior = 0;
    std::size_t delaunay = 0, folds = 0, sharp = 0, nonmanifold_vertices = 0;
    Notes lost_notes, edge_notes, fan_notes;
    detail::RankedPairs crossings{detail::kMaxMessages};
    std::vector<std::array<std::uint32_t, 2>> free_curve;  // free edges as their triangles run them (certify)
  };
  std::vector<VertexFindings> vertex_found(n_blocks(n_points, kVertexBlock));
  for_blocks(n_points, kVertexBlock, [&](std::size_t blk, std::size_t v_begin, std::size_t v_end) {
    VertexFindings& f = vertex_found[blk];
    PatchTally& tally = tallies.local();
    detail::FanCounter fans;
    std::vector<std::size_t> patches_here;
    std::vector<EdgeUse> uses;
    std::vector<Sphere> spheres;  // of the triangles around the vertex (surface)
    std::vector<char> sphere_made;
    for (std::size_t vi = v_begin; vi < v_end; ++vi) {
      const auto v = static_cast<std::uint32_t>(vi);
      std::uint32_t* begin = around.data() + first_around[v];
      const std::size_t n = first_around[v + 1] - first_around[v];
      if (n == 0) {
        ++f.lost;
        if (f.lost_notes.wants()) f.lost_notes.add("point " + std::to_string(v) + " is in no triangle");
        continue;
      }
      ++f.vertices;
      std::sort(begin, begin + n);  // triangle order, whatever order the places were taken in
      patches_here.clear();
      for (std::size_t k = 0; k < n && has_patches; ++k) patches_here.push_back(patch_of(begin[k]));
      std::sort(patches_here.begin(), patches_here.end());
      patches_here.erase(std::unique(patches_here.begin(), patches_here.end()), patches_here.end());
      for (std::size_t p : patches_here) ++tally.vertices[p];
      // The triangles around each vertex (all patches): one fan each.
      const std::size_t n_fans = fans.count(v, begin, n, tris, [](std::uint32_t) { return true; });
      if (n_fans > 1) {
        ++f.nonmanifold_vertices;
        for (std::size_t p : patches_here) tally.bad_vertex[p] = 1;
        if (f.fan_notes.wants())
          f.fan_notes.add("vertex " + std::to_string(v) + " has " + std::to_string(n_fans) + " fans of triangles");
      }

      if (!certify)
        detail::find_adjacent_pairs(v, begin, n, Q.data(), tris, degenerate.data(), plane, *grid, f.crossings);
      // Made when an edge needs them: a triangle's at its lowest two corners only.
      spheres.assign(plane ? 0 : n, Sphere{});
      sphere_made.assign(plane ? 0 : n, 0);
      const auto sphere = [&](std::uint32_t t) -> const Sphere& {
        const auto k = static_cast<std::size_t>(std::lower_bound(begin, begin + n, t) - begin);
        if (!sphere_made[k]) {
          spheres[k] = sphere_of(t);
          sphere_made[k] = 1;
        }
        return spheres[k];
      };

      // The uses of the edges whose lower end is v, from the triangles around v
      // (each once), in (hi, triangle) order.
      uses.clear();
      for (std::size_t i = 0; i < n; ++i) {
        const std::uint32_t t = begin[i];
        if (i > 0 && begin[i - 1] == t) continue;  // v twice in t
        for (int k = 0; k < 3; ++k) {
          const std::uint32_t a = tris[t][k], b = tris[t][(k + 1) % 3], c = tris[t][(k + 2) % 3];
          if (std::min(a, b) == v) uses.push_back({v, std::max(a, b), t, a < b, c});
        }
      }
      std::sort(uses.begin(), uses.end(), [](const EdgeUse& x, const EdgeUse& y) {
        return x.hi != y.hi ? x.hi < y.hi : x.tri < y.tri;
      });
      for (std::size_t i = 0; i < uses.size();) {
        std::size_t j = i;
        while (j < uses.size() && uses[j].hi == uses[i].hi) ++j;
        const EdgeUse& e = uses[i];
        const std::uint64_t key = (std::uint64_t{e.lo} << 32) | e.hi;
        // Only an edge between two loop points can be a loop segment (likewise constraints).
        const bool loop_ends = on_loop[e.lo] && on_loop[e.hi];
        auto bit = loop_ends ? std::lower_bound(boundary.begin(), boundary.end(), std::make_pair(key, false))
                             : boundary.end();
        const bool on_boundary = bit != boundary.end() && bit->first == key;
        for (auto q = bit; q != boundary.end() && q->first == key; ++q)
          boundary_met[static_cast<std::size_t>(q - boundary.begin())] = 1;
        const auto cit = on_constraint[e.lo] && on_constraint[e.hi]
                             ? std::lower_bound(constraints.begin(), constraints.end(), key)
                             : constraints.end();
        const bool constraint = cit != constraints.end() && *cit == key;
        if (constraint && j - i == 2 && uses[i].forward != uses[i + 1].forward)
          constraint_met[static_cast<std::size_t>(cit - constraints.begin())] = 1;
        const auto name = [&e] { return std::to_string(e.lo) + "-" + std::to_string(e.hi); };
        ++f.edges;
        // Per patch: its edges, and whether each has the triangles of that patch its
        // loops call for (one on a loop segment, two inside or on a seam within it).
        for (std::size_t k = i; k < j && has_patches; ++k) {
          const std::size_t p = patch_of(uses[k].tri);
          bool seen_before = false;
          for (std::size_t q = i; q < k && !seen_before; ++q) seen_before = patch_of(uses[q].tri) == p;
          if (seen_before) continue;
          std::size_t c = 0;
          for (std::size_t q = k; q < j; ++q) c += patch_of(uses[q].tri) == p ? 1 : 0;
          ++tally.edges[p];
          const detail::PatchSegment* seg = loop_ends ? find_segment(key, static_cast<std::uint32_t>(p)) : nullptr;
          if (seg) segment_used[static_cast<std::size_t>(seg - segments.data())] = 1;
          if (c != (seg && seg->uses == 1 ? 1u : 2u)) ++tally.edge_mismatch[p];
        }
        if (j - i == 1) {
          ++f.free_edges;
          if (certify) f.free_curve.push_back(e.forward ? std::array<std::uint32_t, 2>{e.lo, e.hi}
                                                        : std::array<std::uint32_t, 2>{e.hi, e.lo});
        }
        if (j - i > 2 || (j - i == 2 && uses[i].forward == uses[i + 1].forward)) {
          ++f.nonmanifold_edges;
          if (f.edge_notes.wants())
            f.edge_notes.add("edge " + name() + " is used " + std::to_string(j - i) + " times or twice the same way");
        } else if (j - i == 1) {
          // A free edge must be a loop segment used by one loop, in its direction.
          const bool seam = on_boundary && bit + 1 != boundary.end() && (bit + 1)->first == key;
          if (!on_boundary || seam || bit->second != e.forward) {
            ++f.open_interior;
            if (f.edge_notes.wants())
              f.edge_notes.add("edge " + name() + " has one triangle but is not a loop segment in that direction");
          }
        } else if (on_boundary || constraint) {
          // A seam between patches (or within one), or a curve embedded in a patch: a
          // constraint, like a boundary segment in the plane, so the Delaunay tests do
          // not apply across it.
        } else if (plane) {
          if (detail::breaks_local_delaunay(P, tris[uses[i].tri], uses[i + 1].opposite)) {
            ++f.delaunay;
            if (has_patches) ++tally.delaunay[patch_of(uses[i].tri)];
            if (f.edge_notes.wants()) f.edge_notes.add("edge " + name() + " is not locally Delaunay");
          }
        } else {
          const std::uint32_t t1 = uses[i].tri, t2 = uses[i + 1].tri;
          const Sphere &g1 = sphere(t1), &g2 = sphere(t2);
          if (g1.radius2 > 0 && g2.radius2 > 0) {
            // A fold: the two triangles lie nearly on top of each other (normals more
            // than 150 degrees apart). A sharp apex with few neighbours (a CAD cone's
            // tip) legitimately bends its facets by up to about 140 degrees.
            const double cos_normals = dot(g1.normal, g2.normal);
            if (cos_normals < detail::kFoldCos) {
              ++f.folds;
              if (f.edge_notes.wants()) f.edge_notes.add("edge " + name() + ": its two triangles fold against each other");
            }
            if (cos_normals < detail::kSharpCos) ++f.sharp;
            if (detail::strictly_inside_sphere(Q[tris[t1][0]], g1.centre, g1.radius2, Q[uses[i + 1].opposite]) &&
                detail::strictly_inside_sphere(Q[tris[t2][0]], g2.centre, g2.radius2, Q[uses[i].opposite])) {
              ++f.delaunay;
              if (has_patches) ++tally.delaunay[patch_of(t1)];
              if (f.edge_notes.wants()) f.edge_notes.add("edge " + name() + " breaks Definition 4 d)");
            }
          }
        }
        i = j;
      }
    }
    ticker.add((first_around[v_end] - first_around[v_begin]) / 3);
  });

  // The per-patch sums.
  PatchTally tally(n_patches);
  for (const PatchTally& t : tallies) {
    for (std::size_t p = 0; p < n_patches; ++p) {
      tally.faces[p] += t.faces[p];
      tally.edges[p] += t.edges[p];
      tally.vertices[p] += t.vertices[p];
      tally.edge_mismatch[p] += t.edge_mismatch[p];
      tally.delaunay[p] += t.delaunay[p];
      tally.bad_vertex[p] |= t.bad_vertex[p];
      tally.max_cot[p] = std::max(tally.max_cot[p], t.max_cot[p]);
    }
  }
  tallies.clear();

  detail::RankedPairs crossings(detail::kMaxMessages);
  Notes lost_notes, orientation_notes, degenerate_notes, edge_notes, boundary_notes, constraint_notes, fan_notes,
      euler_notes, foreign_notes, crossing_notes;
  std::size_t n_edges = 0, n_vertices = 0;
  double max_cot = -INFINITY;
  for (const TriangleFindings& f : tri_found) {
    rep.n_bad_orientation += f.bad_orientation;
    rep.n_degenerate += f.degenerate;
    rep.n_foreign_triangles += f.foreign;
    max_cot = std::max(max_cot, f.max_cot);
    orientation_notes.append(f.orientation_notes);
    degenerate_notes.append(f.degenerate_notes);
    foreign_notes.append(f.foreign_notes);
  }
  for (const VertexFindings& f : vertex_found) {
    rep.n_lost_points += f.lost;
    n_vertices += f.vertices;
    n_edges += f.edges;
    rep.n_free_edges += f.free_edges;
    rep.n_nonmanifold_edges += f.nonmanifold_edges;
    rep.n_open_interior_edges += f.open_interior;
    rep.n_delaunay_violations += f.delaunay;
    rep.n_folds += f.folds;
    rep.n_sharp_edges += f.sharp;
    rep.n_nonmanifold_vertices += f.nonmanifold_vertices;
    lost_notes.append(f.lost_notes);
    edge_notes.append(f.edge_notes);
    fan_notes.append(f.fan_notes);
    crossings.merge(f.crossings);
  }
  std::vector<TriangleFindings>().swap(tri_found);
  // Pass 4b: the free curves, and whether the proof stands. If it does not, the
  // pairs that share a corner are tested now (pass 3 did not), around their least
  // shared corner as there.
  bool certified = certify && rep.n_nonmanifold_edges == 0 && rep.n_nonmanifold_vertices == 0;
  if (certified) {
    std::vector<std::array<std::uint32_t, 2>> free_curve;
    for (const VertexFindings& f : vertex_found)
      free_curve.insert(free_curve.end(), f.free_curve.begin(), f.free_curve.end());
    certified = certified && detail::free_curves_bound_once(free_curve, Q.data(), proj);
  }
  std::vector<VertexFindings>().swap(vertex_found);
  if (certify && !certified) {
    ticker.set_total(6.0 * static_cast<double>(n_tris));
    grid.emplace(Q.data(), tris, degenerate.data(), &ticker);
    detail::find_all_adjacent_pairs(first_around.data(), around.data(), n_points, Q.data(), tris, degenerate.data(),
                                    plane, *grid, crossings);
  }
  for (std::size_t p = 0; p < n_patches; ++p) rep.patch_delaunay_violations[p] = tally.delaunay[p];

  // Every loop segment must be an edge.
  for (std::size_t k = 0; k < boundary.size(); ++k) {
    if (boundary_met[k]) continue;
    const std::uint64_t key = boundary[k].first;
    ++rep.n_missing_boundary;
    if (boundary_notes.wants())
      boundary_notes.add("loop segment " + std::to_string(key >> 32) + "-" + std::to_string(key & 0xffffffffu) +
                         " is not an edge");
  }
  for (std::size_t k = 0; k < constraints.size(); ++k) {
    if (constraint_met[k]) continue;
    ++rep.n_missing_constraints;
    if (constraint_notes.wants())
      constraint_notes.add("embedded segment " + std::to_string(constraints[k] >> 32) + "-" +
                           std::to_string(constraints[k] & 0xffffffffu) +
                           " is not an edge with a triangle on each side");
  }
  rep.euler_characteristic = static_cast<long>(n_vertices) - static_cast<long>(n_edges) + static_cast<long>(n_tris);

  // Each patch's Euler characteristic against its loops: 2 - 2g - L. A curve the
  // patch runs both ways (a seam within it) is cut open first, as its loops draw
  // the patch: each of its edges counts twice, each of its vertices once per fan
  // of the patch's triangles left when those edges no longer join them.
  if (has_patches) {
    detail::FanCounter fans;
    std::vector<std::pair<std::uint32_t, std::uint32_t>> seam_vertices;  // (vertex, patch)
    for (const auto& seg : segments) {
      if (seg.uses < 2) continue;
      tally.edges[seg.patch] += 1;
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
      tally.vertices[p] += static_cast<long>(cut) - static_cast<long>(whole);
    }
    for (std::size_t k = 0; k < segments.size(); ++k)
      if (!segment_used[k]) ++tally.edge_mismatch[segments[k].patch];  // a loop segment of none of its triangles
    rep.patch_euler_characteristic.assign(n_patches, 0);
    rep.patch_genus.assign(n_patches, -1);
    for (std::size_t p = 0; p < n_patches; ++p) {
      const long chi = tally.vertices[p] - tally.edges[p] + tally.faces[p];
      const long gap = 2 - static_cast<long>(model.patches[p].loops.size()) - chi;  // 2g
      rep.patch_euler_characteristic[p] = chi;
      if (gap == 0) {
        rep.patch_genus[p] = 0;
      } else if (gap > 0 && gap % 2 == 0 && tally.edge_mismatch[p] == 0 && !tally.bad_vertex[p]) {
        rep.patch_genus[p] = static_cast<int>(gap / 2);
        ++rep.n_patches_with_genus;
      } else {
        ++rep.n_bad_euler;
        if (euler_notes.wants())
          euler_notes.add("patch " + std::to_string(p) + ": Euler characteristic " + std::to_string(chi) + " with " +
                          std::to_string(model.patches[p].loops.size()) + " loop(s) matches no genus");
      }
    }
  }
  BigVector<std::uint32_t>().swap(around);
  BigVector<std::uint32_t>().swap(first_around);

  // Pass 4. No two triangles meet where they should not: the pairs that share no
  // corner (those that do, pass 3 tested).
  if (!certified) {
    grid->find_disjoint_pairs(plane, crossings, &ticker);
    grid.reset();
  }
  const detail::SelfIntersections found_crossings = crossings.result();
  rep.n_intersections = found_crossings.n_pairs;
  for (const auto& pair : found_crossings.examples)
    crossing_notes.add("triangles " + std::to_string(pair[0]) + " and " + std::to_string(pair[1]) +
                       " meet where they should not");

  // Angles: the smallest per patch (0 for a patch without triangles), the 1st percentile.
  rep.min_angle_deg = n_tris == 0 ? 0 : detail::cot_degrees(max_cot);
  for (std::size_t p = 0; p < n_patches; ++p)
    rep.patch_min_angle_deg[p] = tally.faces[p] > 0 ? detail::cot_degrees(tally.max_cot[p]) : 0;
  if (!corner_cot.empty()) {
    // The angle of rank 1% from the smallest: the cotangent of that rank from the largest.
    auto nth = corner_cot.begin() + static_cast<std::ptrdiff_t>(corner_cot.size() / 100);
    std::nth_element(corner_cot.begin(), nth, corner_cot.end(), std::greater<float>());
    rep.angle_p01_deg = detail::cot_degrees(static_cast<double>(*nth));
  }

  // The first messages, in the order of the checks.
  Notes all;
  for (const Notes* n : {&lost_notes, &orientation_notes, &degenerate_notes, &edge_notes, &boundary_notes,
                         &constraint_notes, &fan_notes, &euler_notes, &foreign_notes, &crossing_notes})
    all.append(*n);
  rep.messages = std::move(all.first);
  ticker.finish();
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
