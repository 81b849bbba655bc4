#pragma once
// Builders of in-memory plane models for tests (fixed seeds only).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include <sdmesh/model.h>

#include "generate/splitmix.h"

namespace sdmesh::test {

struct XY {
  double x, y;
};

// A deterministic generator (splitmix64), independent of the standard library's
// distributions so that test inputs are the same everywhere.
class Rng : public detail::SplitMix64 {  // the generators' own splitmix64
 public:
  using SplitMix64::SplitMix64;
  using SplitMix64::uniform;
  double uniform(double a, double b) { return a + (b - a) * uniform(); }
};

// Appends points as curve points (owner -1) and a curve through them, closed (its
// first point repeated at the end) when `closed`; returns the curve's index.
inline std::uint32_t add_curve(Model& m, const std::vector<Point3>& points, bool closed) {
  Curve c;
  for (const Point3& p : points) {
    c.points.push_back(static_cast<std::uint32_t>(m.points.size()));
    m.points.push_back(p);
    m.owner.push_back(-1);
  }
  if (closed && !c.points.empty()) c.points.push_back(c.points.front());
  m.curves.push_back(c);
  return static_cast<std::uint32_t>(m.curves.size() - 1);
}

// Appends interior points of patch 0 on a grid x grid lattice of [0, w]^2 (the
// lattice's inner nodes, each moved by up to 0.3 of a step on each axis, fixed
// seed), leaving out those within gap of a segment of any chain.
inline void add_jittered_grid(Model& m, double w, int grid, std::uint64_t seed,
                              const std::vector<std::vector<Point3>>& chains, double gap) {
  auto dist = [](const Point3& q, const Point3& a, const Point3& b) {
    const double ux = b.x - a.x, uy = b.y - a.y;
    const double t = std::max(0.0, std::min(1.0, ((q.x - a.x) * ux + (q.y - a.y) * uy) / (ux * ux + uy * uy)));
    return std::hypot(q.x - a.x - t * ux, q.y - a.y - t * uy);
  };
  detail::SplitMix64 rng(seed);
  const double h = w / grid;
  for (int i = 1; i < grid; ++i)
    for (int j = 1; j < grid; ++j) {
      const Point3 q{(i + 0.3 * rng.symmetric()) * h, (j + 0.3 * rng.symmetric()) * h, 0};
      bool near = false;
      for (const auto& chain : chains)
        for (std::size_t k = 0; k + 1 < chain.size() && !near; ++k) near = dist(q, chain[k], chain[k + 1]) < gap;
      if (near) continue;
      m.points.push_back(q);
      m.owner.push_back(0);
    }
}

// A one-patch plane model: loops[0] counter-clockwise outer, the rest clockwise
// holes (as given), each one closed curve; interior points owned by patch 0.
inline Model plane_model(const std::vector<std::vector<XY>>& loops, const std::vector<XY>& interior,
                         int tag = 1) {
  Model m;
  Patch patch;
  patch.tag = tag;
  for (const auto& loop : loops) {
    Curve c;
    const auto first = static_cast<std::uint32_t>(m.points.size());
    for (const XY& p : loop) {
      c.points.push_back(static_cast<std::uint32_t>(m.points.size()));
      m.points.push_back({p.x, p.y, 0});
      m.owner.push_back(-1);
    }
    c.points.push_back(first);
    Loop l;
    l.curves.push_back({static_cast<std::uint32_t>(m.curves.size()), false});
    m.curves.push_back(std::move(c));
    patch.loops.push_back(std::move(l));
  }
  for (const XY& p : interior) {
    m.points.push_back({p.x, p.y, 0});
    m.owner.push_back(0);
  }
  m.patches.push_back(std::move(patch));
  return m;
}

// A star-shaped polygon around (cx, cy) with n vertices at radii in [r0, r1],
// counter-clockwise (or clockwise when cw).
inline std::vector<XY> star_polygon(Rng& rng, double cx, double cy, double r0, double r1, int n,
                                    bool cw) {
  std::vector<XY> p;
  for (int i = 0; i < n; ++i) {
    const double t = 2 * M_PI * (i + rng.uniform(0.1, 0.9)) / n;
    const double r = rng.uniform(r0, r1);
    p.push_back({cx + r * std::cos(t), cy + r * std::sin(t)});
  }
  if (cw) std::vector<XY>(p.rbegin(), p.rend()).swap(p);
  return p;
}

// Plain double point-in-polygon (even-odd), for choosing test points well away
// from the boundary; never used to judge results.
inline bool inside(const std::vector<XY>& poly, XY q) {
  bool in = false;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const XY &a = poly[i], &b = poly[j];
    if ((a.y > q.y) != (b.y > q.y) && q.x < (b.x - a.x) * (q.y - a.y) / (b.y - a.y) + a.x) in = !in;
  }
  return in;
}

inline double segment_distance(XY a, XY b, XY q) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  double t = ((q.x - a.x) * dx + (q.y - a.y) * dy) / (dx * dx + dy * dy);
  t = std::fmin(1, std::fmax(0, t));
  return std::hypot(a.x + t * dx - q.x, a.y + t * dy - q.y);
}

inline double boundary_distance(const std::vector<std::vector<XY>>& loops, XY q) {
  double d = INFINITY;
  for (const auto& l : loops)
    for (std::size_t i = 0; i < l.size(); ++i)
      d = std::fmin(d, segment_distance(l[i], l[(i + 1) % l.size()], q));
  return d;
}

// A random domain: star-shaped outer polygon, up to 5 star-shaped holes in
// disjoint slots, interior points; with snap > 0 every coordinate is rounded to
// a multiple of snap (lattice-like, many co-circular and collinear sets).
inline Model random_domain(std::uint64_t seed, int n_interior, double snap, double margin = 0.01) {
  Rng rng(seed);
  auto round = [&](XY p) {
    if (snap > 0) p = {std::round(p.x / snap) * snap, std::round(p.y / snap) * snap};
    return p;
  };
  std::vector<std::vector<XY>> loops;
  auto outer = star_polygon(rng, 0, 0, 0.8, 1.0, 8 + static_cast<int>(rng.next() % 40), false);
  for (auto& p : outer) p = round(p);
  loops.push_back(outer);
  const XY slots[] = {{-0.3, -0.3}, {0.3, -0.3}, {0.0, 0.05}, {-0.3, 0.35}, {0.3, 0.35}};
  for (const XY& s : slots) {
    if (rng.uniform() < 0.35) continue;
    auto hole = star_polygon(rng, s.x, s.y, 0.05, 0.14, 3 + static_cast<int>(rng.next() % 12), true);
    for (auto& p : hole) p = round(p);
    loops.push_back(hole);
  }
  std::vector<XY> pts;
  for (int tries = 0; static_cast<int>(pts.size()) < n_interior && tries < 50 * n_interior + 100;
       ++tries) {
    XY q = round({rng.uniform(-1, 1), rng.uniform(-1, 1)});
    if (!inside(loops[0], q)) continue;
    bool in_hole = false;
    for (std::size_t h = 1; h < loops.size(); ++h) in_hole = in_hole || inside(loops[h], q);
    if (in_hole || boundary_distance(loops, q) < margin) continue;
    bool dup = false;
    for (const XY& r : pts) dup = dup || (r.x == q.x && r.y == q.y);
    if (!dup) pts.push_back(q);
  }
  return plane_model(loops, pts);
}

// Patch p with every loop reversed: curves in the opposite order, each backwards
// (its seams then run the way its neighbours run them).
inline void reverse_loops(Model& m, std::size_t p) {
  for (auto& loop : m.patches[p].loops) {
    std::reverse(loop.curves.begin(), loop.curves.end());
    for (auto& r : loop.curves) r.reversed = !r.reversed;
  }
}

// Two models as one: b's points, curves and patches after a's, its indices shifted.
inline Model concatenate(const Model& a, const Model& b) {
  Model m = a;
  const auto np = static_cast<std::uint32_t>(a.points.size());
  const auto nc = static_cast<std::uint32_t>(a.curves.size());
  const auto npatch = static_cast<int>(a.patches.size());
  for (std::size_t i = 0; i < b.points.size(); ++i) {
    m.points.push_back(b.points[i]);
    m.owner.push_back(b.owner[i] < 0 ? -1 : b.owner[i] + npatch);
  }
  for (Curve c : b.curves) {
    for (auto& v : c.points) v += np;
    m.curves.push_back(c);
  }
  for (Patch p : b.patches) {
    for (auto& loop : p.loops)
      for (auto& r : loop.curves) r.curve += nc;
    m.patches.push_back(p);
  }
  m.source = SourceMap{};
  m.source.file = "bodies.mpc";
  return m;
}

// m moved by dx along x.
inline Model shifted(Model m, double dx) {
  for (auto& q : m.points) q.x += dx;
  return m;
}

/// MPC point records ("x y z owner\n") of n points spread through the ball of
/// radius sqrt(0.8) about the origin (a fixed LCG from seed): a cloud with no
/// surface to mesh, for the tests of a front that cannot close.
inline std::string ball_cloud_records(int n, std::uint64_t seed, int owner) {
  std::string text;
  std::uint64_t s = seed;
  for (int k = 0; k < n;) {
    double q[3];
    for (double& c : q) {
      s = s * 6364136223846793005ULL + 1442695040888963407ULL;
      c = static_cast<double>(s >> 11) * 0x1.0p-53 * 2 - 1;
    }
    if (q[0] * q[0] + q[1] * q[1] + q[2] * q[2] > 0.8) continue;
    text += std::to_string(q[0]) + " " + std::to_string(q[1]) + " " + std::to_string(q[2]) + " " +
            std::to_string(owner) + "\n";
    ++k;
  }
  return text;
}

}  // namespace sdmesh::test
