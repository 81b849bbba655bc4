#include "patches/loop_orientation.h"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

namespace sdmesh::detail {
namespace {

// The vector area (Newell's normal) of a closed polyline, run as used.
Point3 newell_of(const Model& model, const std::vector<std::uint32_t>& pts, bool reversed) {
  Point3 n;
  for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
    const Point3 &a = model.points[pts[i]], &b = model.points[pts[i + 1]];
    n.x += (a.y - b.y) * (a.z + b.z);
    n.y += (a.z - b.z) * (a.x + b.x);
    n.z += (a.x - b.x) * (a.y + b.y);
  }
  if (reversed) n = {-n.x, -n.y, -n.z};
  return n;
}

}  // namespace

// Gmsh's bounding-curve signs are not reliable for OpenCASCADE faces: an inner
// wire can come out running the same way as the outer one (a plate with a round
// hole lists "6 8 9 7 5"). The loops of each patch are made to agree:
//  - in a plane model (every z == 0) by nesting: the loop enclosing the largest
//    area is the outer one, every other loop must turn the other way;
//  - on a surface from the seams: a curve used by two loops ties them (a
//    consistent surface runs it once each way), a breadth-first search over the
//    loops gives each the reversal that agrees with its part's first loop, and
//    within a patch the loops tied to its first loop are reversed where they
//    disagree with it. Loops tied to nothing, or in a part whose ties contradict
//    each other, stay as written (the later checks judge them).
// Which side of a patch is its front is left to the stitcher (flipped_patches).
void orient_loops(Model& model) {
  const bool plane = std::all_of(model.points.begin(), model.points.end(),
                                 [](const Point3& q) { return q.z == 0; });
  auto reverse = [](Loop& loop) {
    std::reverse(loop.curves.begin(), loop.curves.end());
    for (CurveRef& r : loop.curves) r.reversed = !r.reversed;
  };
  if (plane) {
    for (std::size_t p = 0; p < model.patches.size(); ++p) {
      Patch& patch = model.patches[p];
      if (patch.loops.size() < 2) continue;
      std::vector<long double> area(patch.loops.size(), 0);
      for (std::size_t l = 0; l < patch.loops.size(); ++l) {
        for (const CurveRef& r : patch.loops[l].curves) {
          const auto& pts = model.curves[r.curve].points;
          for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
            const Point3 &a = model.points[pts[i]], &b = model.points[pts[i + 1]];
            area[l] += (r.reversed ? -1 : 1) *
                       (static_cast<long double>(a.x) * b.y - static_cast<long double>(b.x) * a.y);
          }
        }
      }
      std::size_t outer = 0;
      for (std::size_t l = 1; l < area.size(); ++l)
        if (std::fabs(area[l]) > std::fabs(area[outer])) outer = l;
      for (std::size_t l = 0; l < area.size(); ++l)
        if (l != outer && (area[l] > 0) == (area[outer] > 0) && area[l] != 0) reverse(patch.loops[l]);
    }
    return;
  }
  // A face that runs a seam both ways (a cylinder's side: rim, seam down, other
  // rim, seam up) has its two rims between the seam's two uses. Closed rims chain
  // either way round, so their signs cannot be checked by chaining, and Gmsh may
  // list both unsigned; on the unrolled face they run opposite ways, so their
  // vector areas (Newell) must point opposite ways: if not, the second is turned.
  for (Patch& patch : model.patches) {
    for (Loop& loop : patch.loops) {
      const std::size_t k = loop.curves.size();
      if (k != 4) continue;  // rim, seam, rim, seam back
      for (std::size_t i = 0; i < 2; ++i) {
        const CurveRef &s1 = loop.curves[(i + 1) % 4], &s2 = loop.curves[(i + 3) % 4];
        CurveRef &r1 = loop.curves[i], &r2 = loop.curves[i + 2];
        if (s1.curve != s2.curve || s1.reversed == s2.reversed || r1.curve == r2.curve) continue;
        const auto& c1 = model.curves[r1.curve].points;
        const auto& c2 = model.curves[r2.curve].points;
        if (c1.front() != c1.back() || c2.front() != c2.back()) continue;
        const Point3 n1 = newell_of(model, c1, r1.reversed), n2 = newell_of(model, c2, r2.reversed);
        if (n1.x * n2.x + n1.y * n2.y + n1.z * n2.z > 0) r2.reversed = !r2.reversed;
      }
    }
  }
  // Loops numbered across patches; each curve's uses (loop, reversed).
  std::vector<std::pair<std::uint32_t, std::uint32_t>> loop_id;  // (patch, loop)
  std::vector<std::vector<std::pair<std::uint32_t, bool>>> uses(model.curves.size());
  for (std::uint32_t p = 0; p < model.patches.size(); ++p)
    for (std::uint32_t l = 0; l < model.patches[p].loops.size(); ++l) {
      const auto id = static_cast<std::uint32_t>(loop_id.size());
      loop_id.push_back({p, l});
      for (const CurveRef& r : model.patches[p].loops[l].curves) uses[r.curve].push_back({id, r.reversed});
    }
  const std::size_t n = loop_id.size();
  // Ties: x[l] ^ x[m] == 1 ^ d_l ^ d_m for a curve used by loops l and m.
  std::vector<std::vector<std::pair<std::uint32_t, int>>> ties(n);
  for (const auto& u : uses) {
    if (u.size() != 2 || u[0].first == u[1].first) continue;
    const int want = 1 ^ (u[0].second ? 1 : 0) ^ (u[1].second ? 1 : 0);
    ties[u[0].first].push_back({u[1].first, want});
    ties[u[1].first].push_back({u[0].first, want});
  }
  std::vector<int> x(n, -1), part(n, -1);
  std::vector<char> contradicted;
  std::vector<std::uint32_t> queue;
  for (std::uint32_t root = 0; root < n; ++root) {
    if (x[root] >= 0) continue;
    const int id = static_cast<int>(contradicted.size());
    contradicted.push_back(0);
    x[root] = 0;
    part[root] = id;
    queue.assign(1, root);
    for (std::size_t head = 0; head < queue.size(); ++head) {
      const std::uint32_t l = queue[head];
      for (auto [m, want] : ties[l]) {
        if (x[m] < 0) {
          x[m] = x[l] ^ want;
          part[m] = id;
          queue.push_back(m);
        } else if ((x[l] ^ x[m]) != want) {
          contradicted[static_cast<std::size_t>(id)] = 1;
        }
      }
    }
  }
  std::uint32_t first = 0;  // id of the current patch's first loop
  for (std::uint32_t id = 0; id < n; ++id) {
    const auto [p, l] = loop_id[id];
    if (l == 0) {
      first = id;
      continue;
    }
    if (part[id] == part[first] && !contradicted[static_cast<std::size_t>(part[id])] && x[id] != x[first])
      reverse(model.patches[p].loops[l]);
  }
}

}  // namespace sdmesh::detail
