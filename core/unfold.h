#pragma once
/// A patch folded back on itself once (docs/algorithm3.md, Recovery 7): its points
/// mapped into the plane as if the patch were flattened out around the fold, for
/// Algorithm 2 to mesh there (fill_mapped(), core/front_recovery.h), and the
/// descent of flips that removes the folds its crest leaves.
#include <algorithm>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/edge_map.h"
#include "core/predicates.h"
#include "core/surface_mesher.h"
#include "core/tolerances.h"
#include "core/vec3.h"

namespace sdmesh::detail {

/// The unfolding of problem's points (map, indexed like problem.points), or false
/// and why: a patch that is not one loop, has all points on one side of its
/// layers' mid-plane, or whose loop does not cross that plane exactly twice.
/// O(n).
bool unfold(const SurfaceProblem& problem, std::vector<Vec2>& map, std::string& why);

/// Flips edges of triangles (indices into pts; consistently oriented, the loop
/// segments in constraints as edge_key(min, max)) where the flip is valid in map
/// and lowers the count of folds (normals over 150 degrees apart) plus Definition
/// 4 d) violations; returns the flips, and in left the folds that stay.
std::size_t mend_folds(const std::vector<Vec3>& pts, const std::vector<Vec2>& map, const EdgeMap& constraints,
                       std::vector<std::array<std::uint32_t, 3>>& triangles, std::size_t& left);

// What we add for a patch folded back on itself, its layers closer than the
// spacing (docs/algorithm3.md, Recovery): the patch's points split by the plane
// through their centroid normal to their best-fit plane; a triangle may have
// corners on both sides only near the fold, the segment joining the two points
// where the patch's loop crosses that plane, and the other layer away from the
// fold is hidden from the acceptance tests.
struct Layers {
  Vec3 centre, normal, fold_a, fold_b;
  double reach = 0;  // how far from the fold a triangle may cross the plane
  double fold_distance(const Vec3& c) const {
    const Vec3 u = fold_b - fold_a;
    const double t = std::clamp(dot(c - fold_a, u) / std::max(dot(u, u), kNoZero), 0.0, 1.0);
    return norm(c - (fold_a + t * u));
  }
  bool near_fold(const Vec3& c) const { return fold_distance(c) <= reach; }
  // Each edge joining the two sides has an end on the fold itself (within 0.6
  // spacings of it): the way round the fold, never straight across the gap.
  bool allows(const Vec3& a, const Vec3& b, const Vec3& p) const {
    auto crossing_ok = [&](const Vec3& u, const Vec3& v) {
      if ((dot(u - centre, normal) < 0) == (dot(v - centre, normal) < 0)) return true;
      return std::min(fold_distance(u), fold_distance(v)) <= 0.3 * reach;
    };
    return crossing_ok(a, b) && crossing_ok(b, p) && crossing_ok(p, a);
  }
  // -1 or +1: the side all three corners lie on, away from the fold; 0 otherwise.
  int side(const Vec3& a, const Vec3& b, const Vec3& p) const {
    const double ha = dot(a - centre, normal), hb = dot(b - centre, normal), hp = dot(p - centre, normal);
    if (near_fold((1.0 / 3) * (a + b + p))) return 0;
    if (ha < 0 && hb < 0 && hp < 0) return -1;
    if (ha >= 0 && hb >= 0 && hp >= 0) return 1;
    return 0;
  }
  // Whether q lies on the other layer than `side`, away from the fold.
  bool hidden(const Vec3& q, int side) const {
    const double h = dot(q - centre, normal);
    return (side < 0 ? h >= 0 : h < 0) && !near_fold(q);
  }
};

/// The layers of a folded patch: false and why where the patch is not one loop
/// crossing its best-fit plane twice.
bool find_layers(const SurfaceProblem& problem, Layers& layers, std::string& why);

}  // namespace sdmesh::detail
