#include "patches/surface_domain.h"

#include <algorithm>
#include <string>
#include <tuple>

#include <sdmesh/error.h>

namespace sdmesh::detail {

SurfacePatch make_surface_patch(const Model& model, std::size_t p) {
  SurfacePatch out;
  std::vector<std::uint32_t> local_of(model.n_points(), ~std::uint32_t{0});
  auto local = [&](std::uint32_t g) {
    if (local_of[g] == ~std::uint32_t{0}) {
      local_of[g] = static_cast<std::uint32_t>(out.global.size());
      out.global.push_back(g);
      const Point3& q = model.points[g];
      out.problem.points.push_back({q.x, q.y, q.z});
    }
    return local_of[g];
  };
  for (const auto& loop : patch_loops(model, p)) {
    std::vector<std::uint32_t> l;
    l.reserve(loop.size());
    for (std::uint32_t g : loop) l.push_back(local(g));
    out.problem.loops.push_back(std::move(l));
  }
  for (std::uint32_t g = 0; g < model.n_points(); ++g)
    if (model.owner[g] == static_cast<int>(p)) local(g);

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
