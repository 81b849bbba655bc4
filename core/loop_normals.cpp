// The loop normals the surface front starts from (core/loop_normals.h).
#include "core/loop_normals.h"

#include <algorithm>
#include <limits>

#include "core/tolerances.h"

namespace sdmesh::detail {
namespace {

// n1 = AB x AQ for the nearest interior point Q; a patch without interior points
// uses the loop's own turn (Newell's normal), which is right for an outer loop.
Vec3 boundary_normal(const LoopNormalInput& in, std::uint32_t a, std::uint32_t b, const Vec3& newell, double& weight,
                     char& sure) {
  weight = 1;
  sure = 0;
  const Vec3 &A = in.points[a], &B = in.points[b];
  const Vec3 u = B - A;
  std::vector<std::uint32_t> near;
  // (|AB| may underflow to 0 for points 1e-160 apart: then no Q gives a normal.)
  if (in.has_interior && norm(u) > 0) {
    // Q: the interior point nearest the segment among those whose foot lies on it
    // and within 4 |AB| of it (the domain side is right there, across no boundary:
    // a sure normal); failing that, the interior point nearest the segment. Equal
    // distances go to the lower index, so the answer does not depend on the order
    // a query lists its points in. Balls about the midpoint M, growing: a point at
    // distance d from AB lies within d + |AB| / 2 of M, and within
    // sqrt(d^2 + |AB|^2 / 4) when its foot is on AB.
    // On a folded patch, the other layer's points are no interior points of this
    // segment's side.
    const int side = in.layers ? in.layers->side(A, B, B) : 0;
    auto other = [&](std::uint32_t q) { return side != 0 && in.layers->hidden(in.points[q], side); };
    const Vec3 M = 0.5 * (A + B);
    const double L = norm(u), uu = dot(u, u);
    constexpr double kSure = 4;        // a sure Q lies within 4 |AB| of AB
    constexpr double kMargin = 1e-9;   // relative, for the rounded distances
    struct Best {
      double dist = std::numeric_limits<double>::infinity();
      std::uint32_t q = 0;
      Vec3 n;
      bool better(double d, std::uint32_t i) const { return d < dist || (d == dist && i < q); }
    } on_best, any_best;
    // Bound: the ball grows 1.7 times a round while it holds candidates, 16 times
    // while it holds none; it reaches every point (or 1e300) in a few hundred.
    for (double R = 1.5 * L;; R *= any_best.dist < std::numeric_limits<double>::infinity() ? 1.7 : 16) {
      near.clear();
      in.within(M, R, near);
      for (std::uint32_t q : near) {
        if (q == a || q == b || in.on_loop[q] || other(q)) continue;
        const Vec3 d = in.points[q] - A;
        const Vec3 n = cross(u, d);
        if (!(norm(n) > kCollinearSine * uu)) continue;
        const double t = dot(d, u) / uu;
        const double dist = norm(d - std::clamp(t, 0.0, 1.0) * u);
        if (t > 0 && t < 1 && dist < kSure * L && on_best.better(dist, q)) on_best = {dist, q, n};
        if (any_best.better(dist, q)) any_best = {dist, q, n};
      }
      const double seen = R * (1 - kMargin);  // every point closer than this to M was listed
      // Every sure Q lies within sqrt((4 |AB|)^2 + |AB|^2 / 4) < 4.04 |AB| of M.
      if (on_best.dist < std::numeric_limits<double>::infinity() &&
          (seen >= 4.04 * L || seen * seen >= (on_best.dist * on_best.dist + 0.25 * uu) * (1 + kMargin))) {
        weight = 1 / on_best.dist;
        sure = 1;
        return normalized(on_best.n);
      }
      if (seen >= 4.04 * L && any_best.dist < std::numeric_limits<double>::infinity() &&
          seen >= (any_best.dist + 0.5 * L) * (1 + kMargin)) {
        weight = 1 / any_best.dist;
        return normalized(any_best.n);
      }
      if (near.size() >= in.points.size() || !(R < 1e300)) break;  // every point seen: none off the loops
    }
  }
  in.nearest(0.5 * (A + B), 16, near, [&](std::uint32_t q) { return q == a || q == b; });
  for (std::uint32_t q : near) {
    if (q == a || q == b) continue;
    Vec3 n = cross(u, in.points[q] - A);
    if (norm(n) <= kCollinearSine * dot(u, u)) continue;
    return normalized(dot(n, newell) < 0 ? -1.0 * n : n);
  }
  return normalized(newell);
}

}  // namespace

// Section 5, Fig. 6b: the normal at a boundary segment AB is n1 = AB x AQ, Q the
// nearest interior point, so that Q lies left of AB. Near a reflex part of a loop
// the nearest interior point can lie right of the line AB, so the normals of one
// loop are then made to agree along the loop (consecutive ones point the same
// way), and the loop as a whole keeps the sign most of its segments chose. Only
// "sure" normals take part (Q's foot on AB, Q within a few |AB|); a segment
// without such a Q (a reflex corner, noise: Q far off, n1 pointing anywhere,
// which would turn the rest of the chain) takes the mean of the nearest sure
// normals before and after it along the loop.
std::vector<Vec3> loop_normals(const LoopNormalInput& in, const std::vector<std::uint32_t>& loop) {
  const std::size_t n = loop.size();
  std::vector<Vec3> normal(n);
  Vec3 newell;
  for (std::size_t i = 0; i < n; ++i) newell = newell + cross(in.points[loop[i]], in.points[loop[(i + 1) % n]]);
  std::vector<double> weight(n);
  std::vector<char> sure(n, 0);
  for (std::size_t i = 0; i < n; ++i)
    normal[i] = boundary_normal(in, loop[i], loop[(i + 1) % n], newell, weight[i], sure[i]);
  std::vector<std::size_t> chain;
  for (std::size_t i = 0; i < n; ++i)
    if (sure[i]) chain.push_back(i);
  const bool all = chain.empty();
  if (all) {
    chain.resize(n);
    for (std::size_t i = 0; i < n; ++i) chain[i] = i;
  }
  const std::size_t k = chain.size();
  std::vector<int> sign(k, 1);
  for (std::size_t j = 1; j < k; ++j)
    sign[j] = dot(normal[chain[j]], normal[chain[j - 1]]) * sign[j - 1] >= 0 ? 1 : -1;
  // Each segment votes for its own sign, the closer its point Q the stronger.
  double votes = 0;
  for (std::size_t j = 0; j < k; ++j) votes += sign[j] * weight[chain[j]];
  const int flip = votes >= 0 ? 1 : -1;
  for (std::size_t j = 0; j < k; ++j) normal[chain[j]] = static_cast<double>(sign[j] * flip) * normal[chain[j]];
  if (all) return normal;
  // The others: the mean of the sure normals before and after (cyclic).
  std::vector<std::size_t> before(n), after(n);
  for (std::size_t j = 0; j < k; ++j) {
    const std::size_t from = chain[j], to = chain[(j + 1) % k];
    for (std::size_t i = (from + 1) % n;; i = (i + 1) % n) {
      before[i] = from;
      after[i] = to;
      if (i == to) break;
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (sure[i]) continue;
    const Vec3 mean = normalized(normal[before[i]] + normal[after[i]]);
    normal[i] = norm(mean) > 0 ? mean : normal[before[i]];
  }
  return normal;
}

}  // namespace sdmesh::detail
