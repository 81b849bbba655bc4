#include "core/unfold.h"

#include <algorithm>
#include <cmath>

#include "core/front_recovery.h"  // smallest_eigenvector
#include "core/tolerances.h"

namespace sdmesh::detail {
namespace {
constexpr std::uint32_t kNone = ~std::uint32_t{0};

Vec3 centroid(const std::vector<Vec3>& P) {
  Vec3 centre;
  for (const Vec3& p : P) centre = centre + p;
  return (1.0 / static_cast<double>(P.size())) * centre;
}

// The unit normal of the plane that fits P best about mean_of(i) for point i: the
// eigenvector of the smallest eigenvalue of their covariance.
template <class Mean>
Vec3 covariance_normal(const std::vector<Vec3>& P, Mean mean_of) {
  double cov[3][3] = {};
  for (std::uint32_t i = 0; i < P.size(); ++i) {
    const Vec3 d = P[i] - mean_of(i);
    const double e[3] = {d.x, d.y, d.z};
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) cov[r][c] += e[r] * e[c];
  }
  return smallest_eigenvector(cov);
}

}  // namespace

// The unfolding of a patch folded back on itself once (docs/algorithm3.md, Folds):
// every point mapped into the plane as if the patch were flattened out around its
// fold. The layers' mid-plane: the best-fit plane, then three times the plane
// whose normal is the smallest eigenvector of the two sides' pooled covariance
// (each side about its own mean; the two layers of a fold are then parallel to
// it whatever their lengths) through the middle of the sides' means. The fold: the
// line through the two points where the patch's one loop crosses the mid-plane.
// A point at height h over the mid-plane and distance w behind the fold maps to
// (its place along the fold, its arc length around a half cylinder of radius r =
// the median |h| on the fold): lower layer (h < 0) first, upper layer mirrored.
bool unfold(const SurfaceProblem& problem, std::vector<Vec2>& map, std::string& why) {
  const auto& P = problem.points;
  if (problem.loops.size() != 1 || P.size() < 4) {
    why = "not one loop";
    return false;
  }
  Vec3 centre = centroid(P);
  Vec3 n = covariance_normal(P, [&](std::uint32_t) { return centre; });
  for (int round = 0; round < 3; ++round) {
    Vec3 mean[2];
    std::size_t count[2] = {0, 0};
    for (const Vec3& p : P) {
      const int side = dot(p - centre, n) >= 0;
      mean[side] = mean[side] + p;
      ++count[side];
    }
    if (count[0] == 0 || count[1] == 0) {
      why = "all points on one side of the best-fit plane";
      return false;
    }
    for (int side = 0; side < 2; ++side) mean[side] = (1.0 / static_cast<double>(count[side])) * mean[side];
    const Vec3 m = covariance_normal(P, [&](std::uint32_t i) { return mean[dot(P[i] - centre, n) >= 0]; });
    n = dot(m, n) < 0 ? -1.0 * m : m;
    centre = 0.5 * (mean[0] + mean[1]);
  }
  const auto& loop = problem.loops[0];
  std::vector<Vec3> crossing;
  for (std::size_t i = 0; i < loop.size(); ++i) {
    const Vec3 &a = P[loop[i]], &b = P[loop[(i + 1) % loop.size()]];
    const double ha = dot(a - centre, n), hb = dot(b - centre, n);
    if ((ha < 0) != (hb < 0)) crossing.push_back(a + (ha / (ha - hb)) * (b - a));
  }
  if (crossing.size() != 2) {
    why = "the loop crosses the layers' mid-plane " + std::to_string(crossing.size()) + " times, not twice";
    return false;
  }
  Vec3 along = crossing[1] - crossing[0];
  along = along - dot(along, n) * n;
  if (!(norm(along) > 0)) {
    why = "the loop crosses the mid-plane twice at one place";
    return false;
  }
  along = normalized(along);
  Vec3 behind = cross(along, n);  // in the plane, across the fold
  double mean_w = 0;
  std::vector<double> height(P.size());
  for (std::uint32_t i = 0; i < P.size(); ++i) {
    mean_w += dot(P[i] - crossing[0], behind);
    height[i] = std::abs(dot(P[i] - centre, n));
  }
  if (mean_w > 0) behind = -1.0 * behind;  // the points lie behind the fold (w < 0)
  std::nth_element(height.begin(), height.begin() + height.size() / 2, height.end());
  const double r = height[height.size() / 2];
  constexpr double kPi = 3.14159265358979323846;
  map.resize(P.size());
  for (std::uint32_t i = 0; i < P.size(); ++i) {
    const double t = dot(P[i] - crossing[0], along), w = dot(P[i] - crossing[0], behind) + r;
    const double h = dot(P[i] - centre, n);
    double s;
    if (w <= 0) s = h < 0 ? w : kPi * r - w;
    else s = r * std::atan2(w, -h);
    map[i] = {t, s};
  }
  return true;
}

// On an unfolded patch whose layers are closer than its spacing, an edge along
// the fold's crest can have its two triangles reach back to the two layers, over
// 150 degrees apart (a fold to the certificate). A descent removes them: an
// edge is flipped where the flip is valid in the unfolding (both new triangles
// turned there as the old ones) and lowers the count of folds and Definition 4
// d) violations among the quad's five edges (so the whole mesh's count falls
// with every flip, and the descent ends). Returns the flips; left, the folds
// that stay.
std::size_t mend_folds(const std::vector<Vec3>& pts, const std::vector<Vec2>& map, const EdgeMap& constraints,
                       std::vector<std::array<std::uint32_t, 3>>& triangles, std::size_t& left) {
  const std::size_t n_tri = triangles.size();
  EdgeMap half(3 * n_tri + 16);
  for (std::uint32_t t = 0; t < n_tri; ++t)
    for (std::uint32_t k = 0; k < 3; ++k)
      half.insert(edge_key(triangles[t][k], triangles[t][(k + 1) % 3]), 3 * t + k);
  auto normal_of = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    return cross(pts[b] - pts[a], pts[c] - pts[a]);
  };
  auto holds = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t q) {
    return sphere_holds(pts[a], pts[b], pts[c], pts[q]);
  };
  // The far corner of the triangle that runs y -> x (kNone past a loop segment).
  auto across = [&](std::uint32_t x, std::uint32_t y) {
    const std::uint32_t h = half.find(edge_key(y, x));
    return h == EdgeMap::kNone ? kNone : triangles[h / 3][(h % 3 + 2) % 3];
  };
  auto folds_at = [&](std::uint32_t u, std::uint32_t v) {
    const std::uint32_t c = across(v, u), d = across(u, v);  // (u, v, c) and (v, u, d)
    return c != kNone && d != kNone && normals_fold(normal_of(u, v, c), normal_of(v, u, d));
  };
  // Folds plus d) violations at edge u-v (0 at a loop segment).
  auto badness = [&](std::uint32_t u, std::uint32_t v) {
    const std::uint32_t c = across(v, u), d = across(u, v);
    if (c == kNone || d == kNone) return 0;
    return int(normals_fold(normal_of(u, v, c), normal_of(v, u, d))) +
           int(holds(u, v, c, d) && holds(v, u, d, c));
  };
  auto relink = [&](std::uint32_t t1, std::uint32_t t2, const std::array<std::uint32_t, 3>& a,
                    const std::array<std::uint32_t, 3>& b) {
    for (std::uint32_t t : {t1, t2})
      for (std::uint32_t j = 0; j < 3; ++j) half.erase(edge_key(triangles[t][j], triangles[t][(j + 1) % 3]));
    triangles[t1] = a;
    triangles[t2] = b;
    for (std::uint32_t t : {t1, t2})
      for (std::uint32_t j = 0; j < 3; ++j) half.insert(edge_key(triangles[t][j], triangles[t][(j + 1) % 3]), 3 * t + j);
  };
  // A flip of edge u-v (run u -> v by triangle t1) where it is valid in the
  // unfolding: new triangles (c, u, d) and (d, v, c), turned as (u, v, c) is.
  struct Flip {
    std::uint32_t t1, t2;
    std::array<std::uint32_t, 3> old1, old2;
  };
  auto flip = [&](std::uint32_t u, std::uint32_t v, Flip& f) {
    if (constraints.find(edge_key(std::min(u, v), std::max(u, v))) != EdgeMap::kNone) return false;
    const std::uint32_t h1 = half.find(edge_key(u, v)), h2 = half.find(edge_key(v, u));
    if (h1 == EdgeMap::kNone || h2 == EdgeMap::kNone) return false;
    f.t1 = h1 / 3, f.t2 = h2 / 3;
    const std::uint32_t c = triangles[f.t1][(h1 % 3 + 2) % 3], d = triangles[f.t2][(h2 % 3 + 2) % 3];
    if (c == d || half.find(edge_key(c, d)) != EdgeMap::kNone || half.find(edge_key(d, c)) != EdgeMap::kNone)
      return false;
    const int turn = orient2d(map[u], map[v], map[c]);
    if (turn == 0 || orient2d(map[c], map[u], map[d]) != turn || orient2d(map[d], map[v], map[c]) != turn)
      return false;
    f.old1 = triangles[f.t1], f.old2 = triangles[f.t2];
    relink(f.t1, f.t2, {c, u, d}, {d, v, c});
    return true;
  };
  auto undo = [&](const Flip& f) { relink(f.t1, f.t2, f.old1, f.old2); };
  // A flip changes the two triangles of its quad only, so the badness of the
  // quad's four sides and of its diagonal is all that changes: delta is exact.
  auto flip_delta = [&](std::uint32_t u, std::uint32_t v, Flip& f, int& delta) {
    const std::uint32_t c = across(v, u), d = across(u, v);
    if (c == kNone || d == kNone) return false;
    const int before = badness(u, v) + badness(v, c) + badness(c, u) + badness(u, d) + badness(d, v);
    if (!flip(u, v, f)) return false;
    delta = badness(c, d) + badness(v, c) + badness(c, u) + badness(u, d) + badness(d, v) - before;
    return true;
  };
  // Depth-first over sequences of up to `depth` flips, each of an edge of the
  // quads flipped so far (starting from u-v's); keeps the first sequence whose
  // deltas sum below zero, else undoes everything. Returns the flips kept.
  std::vector<Flip> done;
  std::vector<std::array<std::uint32_t, 2>> edges;
  auto search = [&](auto&& self, int depth, int sum) -> bool {
    const std::size_t n_edges = edges.size();
    for (std::size_t i = 0; i < n_edges; ++i) {
      const auto e = edges[i];
      Flip f;
      int delta = 0;
      if (!flip_delta(e[0], e[1], f, delta)) continue;
      done.push_back(f);
      if (sum + delta < 0) return true;
      if (depth > 1) {
        const std::uint32_t c = triangles[f.t1][0], u = triangles[f.t1][1], d = triangles[f.t1][2],
                            v = triangles[f.t2][1];
        edges.insert(edges.end(), {{c, d}, {c, u}, {u, d}, {d, v}, {v, c}});
        if (self(self, depth - 1, sum + delta)) return true;
        edges.resize(n_edges);
      }
      undo(f);
      done.pop_back();
    }
    return false;
  };
  auto improve = [&](std::uint32_t u, std::uint32_t v, int depth) {
    edges.clear();
    done.clear();
    const std::uint32_t c = across(v, u), d = across(u, v);
    edges.push_back({u, v});
    if (c != kNone) edges.insert(edges.end(), {{v, c}, {c, u}});
    if (d != kNone) edges.insert(edges.end(), {{u, d}, {d, v}});
    return search(search, depth, 0) ? done.size() : std::size_t{0};
  };
  // Passes over every edge that is bad or next to a bad one, two flips deep;
  // then three deep where folds are left. Each kept sequence lowers the mesh's
  // count of folds and d) violations, so the passes end.
  std::size_t flips = 0;
  for (int depth = 2; depth <= 3; ++depth) {
    for (int pass = 0; pass < 64; ++pass) {
      std::size_t made = 0;
      for (std::uint32_t t1 = 0; t1 < n_tri; ++t1) {
        for (std::uint32_t k = 0; k < 3; ++k) {
          const std::uint32_t u = triangles[t1][k], v = triangles[t1][(k + 1) % 3];
          if (u > v && half.find(edge_key(v, u)) != EdgeMap::kNone) continue;  // each edge once
          const std::uint32_t c = across(v, u), d = across(u, v);
          const int here = badness(u, v) + (c == kNone ? 0 : badness(v, c) + badness(c, u)) +
                           (d == kNone ? 0 : badness(u, d) + badness(d, v));
          if (here == 0 || (depth > 2 && !folds_at(u, v))) continue;
          const std::size_t kept = improve(u, v, depth);
          made += kept;
          if (kept) break;  // t1 may have changed: on to the next triangle
        }
      }
      flips += made;
      if (made == 0) break;
    }
  }
  left = 0;
  for (const auto& t : triangles)
    for (std::uint32_t k = 0; k < 3; ++k) {
      const std::uint32_t u = t[k], v = t[(k + 1) % 3];
      if (u < v && folds_at(u, v)) ++left;
    }
  return flips;
}

// The layers of a folded patch (see Layers): the best-fit plane's normal through
// the centroid; the fold joins the two points where the one loop changes side.
bool find_layers(const SurfaceProblem& problem, Layers& layers, std::string& why) {
  if (problem.loops.size() != 1 || problem.points.size() < 4) {
    why = "not one loop";
    return false;
  }
  const auto& P = problem.points;
  const Vec3 centre = centroid(P);
  layers.normal = covariance_normal(P, [&](std::uint32_t) { return centre; });
  layers.centre = centre;
  const auto& loop = problem.loops[0];
  const std::size_t n = loop.size();
  std::vector<std::size_t> change;
  double length = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 &a = P[loop[i]], &b = P[loop[(i + 1) % n]];
    length += norm(b - a);
    if ((dot(a - centre, layers.normal) < 0) != (dot(b - centre, layers.normal) < 0)) change.push_back(i);
  }
  if (change.size() != 2) {
    why = "the loop crosses the layers' plane " + std::to_string(change.size()) + " times, not twice";
    return false;
  }
  auto middle = [&](std::size_t i) { return 0.5 * (P[loop[i]] + P[loop[(i + 1) % n]]); };
  layers.fold_a = middle(change[0]);
  layers.fold_b = middle(change[1]);
  layers.reach = 2 * length / static_cast<double>(n);
  return true;
}

}  // namespace sdmesh::detail
