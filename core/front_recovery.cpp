#include "core/front_recovery.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <numeric>
#include <unordered_map>

#include <Eigen/Eigenvalues>

#include "core/edge_map.h"
#include "core/plane_mesher.h"
#include "core/predicates.h"
#include "core/spatial_index.h"
#include "core/tolerances.h"

namespace sdmesh::detail {
namespace {

// A region: the front segments bounding it (indices into the front) and the
// unreached points inside it.
struct Region {
  std::vector<std::uint32_t> segments;
  std::vector<std::uint32_t> unreached;
};


// Whether two projected segments meet anywhere but in a shared end: a crossing, a
// touch, or an overlap along a line. Exact (orient2d).
bool segments_meet(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d, int shared) {
  const int o1 = orient2d(a, b, c), o2 = orient2d(a, b, d);
  const int o3 = orient2d(c, d, a), o4 = orient2d(c, d, b);
  auto within = [](const Vec2& p, const Vec2& q, const Vec2& r) {  // r on segment pq (collinear)
    return std::min(p.x, q.x) <= r.x && r.x <= std::max(p.x, q.x) && std::min(p.y, q.y) <= r.y &&
           r.y <= std::max(p.y, q.y);
  };
  if (shared == 2) return true;  // the same segment, or run both ways: a slit
  if (shared == 1) {
    // Only an overlap along the common line is a meeting beyond the shared end.
    if (o1 != 0 || o2 != 0) return false;
    return (!(c.x == a.x && c.y == a.y) && !(c.x == b.x && c.y == b.y) && within(a, b, c)) ||
           (!(d.x == a.x && d.y == a.y) && !(d.x == b.x && d.y == b.y) && within(a, b, d)) ||
           (!(a.x == c.x && a.y == c.y) && !(a.x == d.x && a.y == d.y) && within(c, d, a)) ||
           (!(b.x == c.x && b.y == c.y) && !(b.x == d.x && b.y == d.y) && within(c, d, b));
  }
  if (o1 * o2 < 0 && o3 * o4 < 0) return true;
  return (o1 == 0 && within(a, b, c)) || (o2 == 0 && within(a, b, d)) ||
         (o3 == 0 && within(c, d, a)) || (o4 == 0 && within(c, d, b));
}

// Fills one region through a map of its points into the plane (place(g) for point
// g; counter-clockwise there is the surface's side); appends its triangles (in the
// points' indices) or returns why it cannot.
template <class Place>
std::string fill_mapped_region(const StalledFront& front, const Region& region,
                               const std::vector<std::uint32_t>& vertices, Place place,
                               std::vector<std::array<std::uint32_t, 3>>& out) {
  PlaneProblem problem;
  std::unordered_map<std::uint32_t, std::uint32_t> local;
  local.reserve(vertices.size() + region.unreached.size());
  std::vector<std::uint32_t> global;
  auto add = [&](std::uint32_t g) {
    const auto [it, fresh] = local.emplace(g, static_cast<std::uint32_t>(global.size()));
    if (fresh) {
      global.push_back(g);
      problem.points.push_back(place(g));
    }
    return it->second;
  };
  for (std::uint32_t v : vertices) add(v);
  for (std::uint32_t v : region.unreached) add(v);
  const std::vector<Vec2>& P = problem.points;

  // One-to-one: distinct projected points, ...
  {
    std::vector<std::uint32_t> order(P.size());
    std::iota(order.begin(), order.end(), 0u);
    std::sort(order.begin(), order.end(), [&](std::uint32_t i, std::uint32_t j) {
      return P[i].x != P[j].x ? P[i].x < P[j].x : P[i].y < P[j].y;
    });
    for (std::size_t k = 1; k < order.size(); ++k)
      if (P[order[k]].x == P[order[k - 1]].x && P[order[k]].y == P[order[k - 1]].y)
        return "two points project onto one";
  }
  // ... the region on the left of its segments (positive projected area), ...
  std::vector<std::array<std::uint32_t, 2>> seg;
  seg.reserve(region.segments.size());
  double twice_area = 0;
  for (std::uint32_t s : region.segments) {
    seg.push_back({local.at(front.segments[s][0]), local.at(front.segments[s][1])});
    const Vec2 &a = P[seg.back()[0]], &b = P[seg.back()[1]];
    twice_area += a.x * b.y - a.y * b.x;
  }
  if (!(twice_area > 0)) return "its projection turns the wrong way";
  // The embedded segments inside the region: constraints of Algorithm 2 there,
  // tested for crossings with the rest below.
  for (const auto& c : front.constraints) {
    const auto i = local.find(c[0]), j = local.find(c[1]);
    if (i != local.end() && j != local.end()) problem.constraints.push_back({i->second, j->second});
  }
  std::vector<std::array<std::uint32_t, 2>> all = seg;
  all.insert(all.end(), problem.constraints.begin(), problem.constraints.end());
  // ... and segments that meet in shared ends only (a grid of cells about one
  // segment long, so that the test is near linear).
  {
    double lo_x = std::numeric_limits<double>::infinity(), lo_y = lo_x, hi_x = -lo_x, hi_y = -lo_x;
    double length = 0;
    for (const auto& s : all) {
      for (std::uint32_t v : s) {
        lo_x = std::min(lo_x, P[v].x), hi_x = std::max(hi_x, P[v].x);
        lo_y = std::min(lo_y, P[v].y), hi_y = std::max(hi_y, P[v].y);
      }
      length += std::hypot(P[s[1]].x - P[s[0]].x, P[s[1]].y - P[s[0]].y);
    }
    const double extent = std::max(hi_x - lo_x, hi_y - lo_y);
    const double cell = std::max({length / all.size(), extent / 512, kNoZero});
    const int nx = std::min(512, static_cast<int>((hi_x - lo_x) / cell) + 1);
    const int ny = std::min(512, static_cast<int>((hi_y - lo_y) / cell) + 1);
    auto col = [&](double x) { return std::clamp(static_cast<int>((x - lo_x) / cell), 0, nx - 1); };
    auto row = [&](double y) { return std::clamp(static_cast<int>((y - lo_y) / cell), 0, ny - 1); };
    std::vector<std::vector<std::uint32_t>> cells(static_cast<std::size_t>(nx) * ny);
    for (std::uint32_t i = 0; i < all.size(); ++i) {
      const Vec2 &a = P[all[i][0]], &b = P[all[i][1]];
      for (int x = col(std::min(a.x, b.x)); x <= col(std::max(a.x, b.x)); ++x)
        for (int y = row(std::min(a.y, b.y)); y <= row(std::max(a.y, b.y)); ++y)
          cells[static_cast<std::size_t>(y) * nx + x].push_back(i);
    }
    for (const auto& list : cells) {
      for (std::size_t i = 0; i < list.size(); ++i) {
        for (std::size_t j = i + 1; j < list.size(); ++j) {
          const auto &s = all[list[i]], &t = all[list[j]];
          const int shared = (s[0] == t[0] || s[0] == t[1]) + (s[1] == t[0] || s[1] == t[1]);
          if (segments_meet(P[s[0]], P[s[1]], P[t[0]], P[t[1]], shared))
            return "its projection crosses itself";
        }
      }
    }
  }
  // Loops for Algorithm 2: the segments chained head to tail (each loop may pass a
  // point twice where the front touches itself; only the segments matter).
  {
    std::vector<std::vector<std::uint32_t>> out_of(P.size());
    for (std::uint32_t i = 0; i < seg.size(); ++i) out_of[seg[i][0]].push_back(i);
    for (auto& list : out_of) std::reverse(list.begin(), list.end());
    std::vector<char> used(seg.size(), 0);
    for (std::uint32_t i = 0; i < seg.size(); ++i) {
      if (used[i]) continue;
      std::vector<std::uint32_t> loop{seg[i][0]};
      used[i] = 1;
      std::uint32_t at = seg[i][1];
      while (at != seg[i][0]) {
        while (!out_of[at].empty() && used[out_of[at].back()]) out_of[at].pop_back();
        if (out_of[at].empty()) return "its front is not closed";
        const std::uint32_t next = out_of[at].back();
        used[next] = 1;
        loop.push_back(at);
        at = seg[next][1];
      }
      problem.loops.push_back(std::move(loop));
    }
  }
  std::vector<std::array<std::uint32_t, 3>> tris;
  try {
    tris = mesh_plane(problem);
  } catch (const FrontError& e) {
    return std::string("Algorithm 2 in the projection failed: ") + e.what();
  }
  // The fill must use every point and seal the front: each directed edge at most
  // once, every edge either a front segment (run its way) or run both ways.
  std::vector<char> used(P.size(), 0);
  EdgeMap directed(3 * tris.size() + 16);
  for (const auto& t : tris) {
    if (orient2d(P[t[0]], P[t[1]], P[t[2]]) <= 0) return "a degenerate triangle in the projection";
    for (int k = 0; k < 3; ++k) {
      used[t[k]] = 1;
      const std::uint64_t key = edge_key(t[k], t[(k + 1) % 3]);
      if (directed.find(key) != EdgeMap::kNone) return "an edge used twice the same way";
      directed.insert(key, 1);
    }
  }
  if (std::find(used.begin(), used.end(), 0) != used.end()) return "a point outside the projected region";
  EdgeMap boundary(2 * seg.size() + 16);
  for (const auto& s : seg) {
    if (directed.find(edge_key(s[0], s[1])) == EdgeMap::kNone) return "a front segment left open";
    boundary.insert(edge_key(s[0], s[1]), 1);
  }
  for (const auto& t : tris)
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t a = t[k], b = t[(k + 1) % 3];
      if (boundary.find(edge_key(a, b)) == EdgeMap::kNone && directed.find(edge_key(b, a)) == EdgeMap::kNone)
        return "the fill leaves an open edge";
    }
  for (const auto& t : tris) out.push_back({global[t[0]], global[t[1]], global[t[2]]});
  return {};
}

// Fills one region in the projection onto the plane through centre with normal n.
std::string fill_in_plane(const std::vector<Vec3>& points, const StalledFront& front,
                          const Region& region, const std::vector<std::uint32_t>& vertices,
                          const Vec3& centre, const Vec3& n,
                          std::vector<std::array<std::uint32_t, 3>>& out) {
  // A frame e1, e2 with e1 x e2 = n: counter-clockwise in the plane is positive
  // along n in space, so the projected triangles keep the surface's side.
  const Vec3 axis = std::abs(n.x) <= std::abs(n.y) && std::abs(n.x) <= std::abs(n.z)
                        ? Vec3{1, 0, 0}
                        : (std::abs(n.y) <= std::abs(n.z) ? Vec3{0, 1, 0} : Vec3{0, 0, 1});
  const Vec3 e1 = normalized(cross(axis, n)), e2 = cross(n, e1);
  return fill_mapped_region(front, region, vertices, [&](std::uint32_t g) {
    const Vec3 d = points[g] - centre;
    return Vec2{dot(d, e1), dot(d, e2)};
  }, out);
}

// The front's points, each once, in order.
std::vector<std::uint32_t> region_vertices(const StalledFront& front, const Region& r) {
  std::vector<std::uint32_t> vertices;
  for (std::uint32_t s : r.segments)
    for (std::uint32_t v : front.segments[s]) vertices.push_back(v);
  std::sort(vertices.begin(), vertices.end());
  vertices.erase(std::unique(vertices.begin(), vertices.end()), vertices.end());
  return vertices;
}

}  // namespace

Vec3 smallest_eigenvector(const double m[3][3]) {
  Eigen::Matrix3d a;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) a(i, j) = m[i][j];
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(a);
  const Eigen::Vector3d e = solver.eigenvectors().col(0);
  return normalized(Vec3{e.x(), e.y(), e.z()});
}

FrontFill fill_stalled_front(const std::vector<Vec3>& points, const StalledFront& front,
                             bool whole_patch) {
  FrontFill fill;
  const std::size_t m = front.segments.size();
  if (m == 0) {
    if (!front.unreached.empty()) fill.failure = "points left with no front around them";
    return fill;
  }
  // The front as simple cycles: where it touches itself (a point with several
  // segments leaving it) each cycle turns into the tightest region, the outgoing
  // segment first met turning clockwise from the incoming one, seen along the mean
  // normal of the segments at the point. So the pockets the front leaves along a
  // loop become regions of their own, each small enough to lie flat.
  std::unordered_map<std::uint32_t, std::vector<std::uint32_t>> out_of;
  std::unordered_map<std::uint32_t, Vec3> vertex_normal;
  for (std::uint32_t i = 0; i < m; ++i) {
    out_of[front.segments[i][0]].push_back(i);
    for (std::uint32_t v : front.segments[i])
      vertex_normal[v] = vertex_normal[v] + normalized(front.normals[i]);
  }
  std::vector<char> taken(m, 0);
  std::vector<Region> region;
  if (whole_patch) {
    region.emplace_back();
    region[0].segments.resize(m);
    std::iota(region[0].segments.begin(), region[0].segments.end(), 0u);
    taken.assign(m, 1);
  }
  for (std::uint32_t first = 0; first < m; ++first) {
    if (taken[first]) continue;
    Region cycle;
    std::uint32_t at = first;
    taken[first] = 1;
    for (;;) {
      cycle.segments.push_back(at);
      const std::uint32_t u = front.segments[at][0], v = front.segments[at][1];
      std::uint32_t next = m;
      double best = std::numeric_limits<double>::infinity();
      const Vec3 back = points[u] - points[v], nv = normalized(vertex_normal[v]);
      for (std::uint32_t s : out_of[v]) {
        if (taken[s] && s != first) continue;
        const Vec3 ahead = points[front.segments[s][1]] - points[v];
        double turn = std::atan2(dot(nv, cross(ahead, back)), dot(ahead, back));
        if (turn <= 0) turn += 2 * M_PI;
        if (turn < best) best = turn, next = s;
      }
      if (next == m) {
        fill.failure = "the front is not closed at point " + std::to_string(v);
        return fill;
      }
      if (next == first) break;
      taken[next] = 1;
      at = next;
    }
    region.push_back(std::move(cycle));
  }
  const std::size_t n_pieces = region.size();
  // Per cycle: its vector area and its mean normal. A cycle whose region lies on
  // its left seen along the normal (positive area) bounds a region from outside;
  // the others (a hole of the patch the front never reached, the inner side of a
  // ring) go with the nearest cycle of the first kind.
  std::vector<Vec3> area(n_pieces), normal(n_pieces);
  for (std::size_t k = 0; k < n_pieces; ++k) {
    const Vec3 anchor = points[front.segments[region[k].segments[0]][0]];
    for (std::uint32_t i : region[k].segments) {
      const auto& s = front.segments[i];
      area[k] = area[k] + 0.5 * cross(points[s[0]] - anchor, points[s[1]] - anchor);
      normal[k] = normal[k] + norm(points[s[1]] - points[s[0]]) * normalized(front.normals[i]);
    }
  }
  if (whole_patch) normal[0] = area[0];
  std::vector<char> outer(n_pieces);
  for (std::size_t k = 0; k < n_pieces; ++k) outer[k] = dot(area[k], normal[k]) > 0;
  if (std::find(outer.begin(), outer.end(), 1) == outer.end()) outer.assign(n_pieces, 1);
  std::vector<std::uint32_t> owner(n_pieces);
  for (std::uint32_t k = 0; k < n_pieces; ++k) owner[k] = k;
  std::vector<std::uint32_t> cycle_of(m);
  for (std::uint32_t k = 0; k < n_pieces; ++k)
    for (std::uint32_t i : region[k].segments) cycle_of[i] = k;
  // The outer cycle with the segment nearest to q.
  // Brute force on small fronts; else among the segments with the 16 midpoints
  // nearest q (a k-d tree over the midpoints of the outer cycles' segments).
  std::vector<Vec3> midpoints;
  std::vector<std::uint32_t> midpoint_segment;
  std::unique_ptr<PointIndex3> tree;
  if (m * (front.unreached.size() + n_pieces) > 20000000) {
    for (std::uint32_t i = 0; i < m; ++i) {
      if (!outer[cycle_of[i]]) continue;
      midpoints.push_back(0.5 * (points[front.segments[i][0]] + points[front.segments[i][1]]));
      midpoint_segment.push_back(i);
    }
    tree = std::make_unique<PointIndex3>(midpoints);
  }
  std::vector<std::uint32_t> near;
  auto nearest_outer = [&](const Vec3& q) {
    double best = std::numeric_limits<double>::infinity();
    std::uint32_t at = 0;
    if (tree) {
      tree->nearest(q, 16, near);
      for (auto& i : near) i = midpoint_segment[i];
    } else {
      near.resize(m);
      std::iota(near.begin(), near.end(), 0u);
    }
    for (std::uint32_t i : near) {
      const std::uint32_t k = cycle_of[i];
      if (!outer[k]) continue;
      const Vec3 &a = points[front.segments[i][0]], &b = points[front.segments[i][1]];
      const Vec3 ab = b - a;
      const double t = std::clamp(dot(q - a, ab) / std::max(dot(ab, ab), kNoZero), 0.0, 1.0);
      const Vec3 d = q - (a + t * ab);
      const double d2 = dot(d, d);
      if (d2 < best) best = d2, at = k;
    }
    return at;
  };
  for (std::uint32_t k = 0; k < n_pieces; ++k) {
    if (outer[k]) continue;
    const auto& s0 = front.segments[region[k].segments[0]];
    owner[k] = nearest_outer(0.5 * (points[s0[0]] + points[s0[1]]));
    auto& to = region[owner[k]].segments;
    to.insert(to.end(), region[k].segments.begin(), region[k].segments.end());
    normal[owner[k]] = normal[owner[k]] + normal[k];
    region[k].segments.clear();
  }
  // Each unreached point goes with the region of the front point nearest to it.
  for (std::uint32_t q : front.unreached) region[nearest_outer(points[q])].unreached.push_back(q);

  std::vector<std::array<std::uint32_t, 3>> triangles;
  for (std::uint32_t k = 0; k < n_pieces; ++k) {
    const Region& r = region[k];
    if (r.segments.empty()) continue;
    const std::vector<std::uint32_t> vertices = region_vertices(front, r);
    // The best-fit plane through the region's points (the eigenvector of the
    // smallest eigenvalue of their covariance), turned to the front's side; the
    // front's mean normal as a second choice.
    Vec3 centre;
    const std::size_t n = vertices.size() + r.unreached.size();
    for (std::uint32_t v : vertices) centre = centre + points[v];
    for (std::uint32_t v : r.unreached) centre = centre + points[v];
    centre = (1.0 / static_cast<double>(n)) * centre;
    double cov[3][3] = {};
    auto accumulate = [&](std::uint32_t v) {
      const Vec3 d = points[v] - centre;
      const double e[3] = {d.x, d.y, d.z};
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) cov[i][j] += e[i] * e[j];
    };
    for (std::uint32_t v : vertices) accumulate(v);
    for (std::uint32_t v : r.unreached) accumulate(v);
    Vec3 fit = smallest_eigenvector(cov);
    // Turned so that the region's own loops run counter-clockwise (their vector
    // area; an outer cycle's area points the surface's way).
    Vec3 loop_area;
    for (std::uint32_t i : r.segments) {
      const auto& s = front.segments[i];
      loop_area = loop_area + cross(points[s[0]] - centre, points[s[1]] - centre);
    }
    if (dot(fit, loop_area) < 0) fit = -1.0 * fit;
    Vec3 mean = normalized(loop_area);
    if (dot(mean, normal[k]) < 0) mean = normalized(normal[k]);
    std::string why = fill_in_plane(points, front, r, vertices, centre, fit, triangles);
    if (!why.empty() && norm(mean) > 0) {
      triangles.resize(triangles.size());  // fill_in_plane appends only on success
      const std::string second = fill_in_plane(points, front, r, vertices, centre, mean, triangles);
      if (second.empty()) why.clear();
    }
    if (!why.empty()) {
      fill.failure = "a region of " + std::to_string(r.segments.size()) + " front segments and " +
                     std::to_string(r.unreached.size()) + " inner points: " + why;
      return fill;
    }
    ++fill.n_regions;
    fill.n_points += n;
  }
  fill.triangles = std::move(triangles);
  return fill;
}

FrontFill fill_mapped(const std::vector<Vec2>& map, const StalledFront& front) {
  FrontFill fill;
  Region whole;
  whole.segments.resize(front.segments.size());
  std::iota(whole.segments.begin(), whole.segments.end(), 0u);
  whole.unreached = front.unreached;
  // Mirrored where the loops turn clockwise in the map (their area's sign), so that
  // the triangles run the loops' way.
  double twice_area = 0;
  for (const auto& s : front.segments) twice_area += map[s[0]].x * map[s[1]].y - map[s[0]].y * map[s[1]].x;
  const double flip = twice_area < 0 ? -1 : 1;
  const std::vector<std::uint32_t> vertices = region_vertices(front, whole);
  const std::string why = fill_mapped_region(front, whole, vertices, [&](std::uint32_t g) {
    return Vec2{map[g].x, flip * map[g].y};
  }, fill.triangles);
  if (!why.empty()) {
    fill.triangles.clear();
    fill.failure = why;
    return fill;
  }
  fill.n_regions = 1;
  fill.n_points = vertices.size() + whole.unreached.size();
  return fill;
}

FrontFill refill_lost_points(const std::vector<Vec3>& points, const std::vector<std::uint32_t>& lost,
                             const std::vector<std::uint8_t>& meshed, const NearestPoints& nearest,
                             const std::vector<std::array<std::uint32_t, 2>>& walls,
                             std::vector<std::array<std::uint32_t, 3>>& triangles) {
  std::vector<std::vector<std::uint32_t>> at(points.size());
  for (std::uint32_t t = 0; t < triangles.size(); ++t)
    for (std::uint32_t v : triangles[t]) at[v].push_back(t);
  for (std::size_t k : {12, 32}) {
    std::vector<char> removed(triangles.size(), 0);
    std::vector<std::uint32_t> near;
    for (std::uint32_t q : lost) {
      nearest(points[q], k, near, [&](std::uint32_t v) { return at[v].empty(); });
      for (std::uint32_t v : near)
        for (std::uint32_t t : at[v]) removed[t] = 1;
    }
    // The hole's boundary: edges of removed triangles whose twin stays.
    EdgeMap gone(3 * triangles.size() + 16);
    for (std::uint32_t t = 0; t < triangles.size(); ++t)
      if (removed[t])
        for (int c = 0; c < 3; ++c) gone.insert(edge_key(triangles[t][c], triangles[t][(c + 1) % 3]), t);
    StalledFront hole;
    for (std::uint32_t t = 0; t < triangles.size(); ++t) {
      if (!removed[t]) continue;
      const auto& tri = triangles[t];
      const Vec3 normal = cross(points[tri[1]] - points[tri[0]], points[tri[2]] - points[tri[0]]);
      for (int c = 0; c < 3; ++c) {
        if (gone.find(edge_key(tri[(c + 1) % 3], tri[c])) != EdgeMap::kNone) continue;
        hole.segments.push_back({tri[c], tri[(c + 1) % 3]});
        hole.normals.push_back(normal);
      }
    }
    // Inside the hole: the lost points, and meshed points all of whose triangles went.
    std::vector<char> on_boundary(points.size(), 0);
    for (const auto& s : hole.segments) on_boundary[s[0]] = on_boundary[s[1]] = 1;
    hole.unreached = lost;
    for (std::uint32_t t = 0; t < triangles.size(); ++t)
      if (removed[t])
        for (std::uint32_t v : triangles[t])
          if (!on_boundary[v] && meshed[v]) {
            on_boundary[v] = 1;  // listed once
            hole.unreached.push_back(v);
          }
    // Embedded segments with a removed triangle on each side lie inside the hole.
    for (const auto& w : walls)
      if (gone.find(edge_key(w[0], w[1])) != EdgeMap::kNone && gone.find(edge_key(w[1], w[0])) != EdgeMap::kNone)
        hole.constraints.push_back(w);
    FrontFill fill = fill_stalled_front(points, hole);
    if (!fill.failure.empty()) continue;
    std::size_t kept = 0;
    for (std::uint32_t t = 0; t < triangles.size(); ++t)
      if (!removed[t]) triangles[kept++] = triangles[t];
    triangles.resize(kept);
    return fill;
  }
  FrontFill none;
  none.failure = "the holes around the lost points could not be filled";
  return none;
}

}  // namespace sdmesh::detail
