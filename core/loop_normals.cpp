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
  if (in.has_interior) {
    // Prefer the interior point nearest the segment among those whose foot lies
    // on the segment: the domain side is right there, across no boundary. Failing
    // that (after widening the search), the interior point nearest the segment.
    for (std::size_t k = 16;; k *= 4) {
      // On a folded patch, the other layer's points are no interior points of
      // this segment's side.
      const int side = in.layers ? in.layers->side(A, B, B) : 0;
      auto other = [&](std::uint32_t q) { return side != 0 && in.layers->hidden(in.points[q], side); };
      in.nearest(0.5 * (A + B), k, near, [&](std::uint32_t q) { return q == a || q == b || in.on_loop[q] || other(q); });
      const bool last = k >= 1024 || near.size() >= in.points.size();
      double best = std::numeric_limits<double>::infinity();
      Vec3 best_n;
      bool best_on = false;
      for (std::uint32_t q : near) {
        if (q == a || q == b || in.on_loop[q] || other(q)) continue;
        const Vec3 d = in.points[q] - A;
        const double t = dot(d, u) / dot(u, u);
        const bool on = t > 0 && t < 1;
        if (!last && !on) continue;
        const Vec3 n = cross(u, d);
        const double dist = norm(d - std::clamp(t, 0.0, 1.0) * u);
        if (norm(n) > kCollinearSine * dot(u, u) && dist < best) best = dist, best_n = n, best_on = on;
      }
      if (best < std::numeric_limits<double>::infinity()) {
        weight = 1 / best;
        // Sure: the foot on AB, and Q no further from AB than a few |AB| (farther,
        // it may lie across a narrow part of the patch).
        sure = best_on && best < 4 * norm(u);
        return normalized(best_n);
      }
      if (last) break;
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
