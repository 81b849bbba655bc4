#include "patches/surface_domain.h"

#include <algorithm>
#include <string>
#include <tuple>

#include <sdmesh/error.h>

#include "core/edge_map.h"

namespace sdmesh::detail {

SurfacePatch make_surface_patch(const PreparedModel& prepared, std::size_t p) {
  const Model& model = *prepared.model;
  SurfacePatch out;
  // Local indices: the loop points in the order the loops meet them (a seam run
  // twice keeps one index), then the embedded curves' points, then the interior
  // points.
  std::size_t n_loop = 0;
  for (const auto& loop : prepared.loops[p]) n_loop += loop.size();
  EdgeMap local_of(n_loop);
  out.global.reserve(n_loop + prepared.interior[p].size());
  out.problem.points.reserve(n_loop + prepared.interior[p].size());
  auto add = [&](std::uint32_t g) {
    out.global.push_back(g);
    const Point3& q = model.points[g];
    out.problem.points.push_back({q.x, q.y, q.z});
  };
  for (const auto& loop : prepared.loops[p]) {
    std::vector<std::uint32_t> l;
    l.reserve(loop.size());
    for (std::uint32_t g : loop) {
      std::uint32_t v = local_of.find(g);
      if (v == EdgeMap::kNone) {
        v = static_cast<std::uint32_t>(out.global.size());
        local_of.insert(g, v);
        add(g);
      }
      l.push_back(v);
    }
    out.problem.loops.push_back(std::move(l));
  }
  // The embedded curves' points (once each, where chains meet, close or touch a
  // loop), and the curves' segments as constraints in local indices.
  for (const auto& c : prepared.embedded[p]) {
    std::array<std::uint32_t, 2> local{};
    for (int k = 0; k < 2; ++k) {
      std::uint32_t v = local_of.find(c[k]);
      if (v == EdgeMap::kNone) {
        v = static_cast<std::uint32_t>(out.global.size());
        local_of.insert(c[k], v);
        add(c[k]);
      }
      local[k] = v;
    }
    out.problem.constraints.push_back(local);
  }
  // Interior points are never on a curve (check_model: a curve point has owner -1).
  for (std::uint32_t g : prepared.interior[p]) add(g);

  // Distinct points: the mesher needs every point to be a place of its own.
  const auto& P = out.problem.points;
  std::vector<std::uint32_t> order(P.size());
  for (std::uint32_t i = 0; i < order.size(); ++i) order[i] = i;
  auto key = [&](std::uint32_t i) { return std::make_tuple(P[i].x, P[i].y, P[i].z, i); };
  std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return key(a) < key(b); });
  for (std::size_t k = 1; k < order.size(); ++k) {
    const Vec3 &a = P[order[k - 1]], &b = P[order[k]];
    if (a.x == b.x && a.y == b.y && a.z == b.z) {
      const std::uint32_t ga = std::min(out.global[order[k - 1]], out.global[order[k]]);
      const std::uint32_t gb = std::max(out.global[order[k - 1]], out.global[order[k]]);
      const long line = gb < model.source.point_line.size() ? model.source.point_line[gb] : 0;
      throw InputError(model.source.file, line,
                       "point " + std::to_string(gb) + " has the same coordinates as point " +
                           std::to_string(ga));
    }
  }
  return out;
}

}  // namespace sdmesh::detail
