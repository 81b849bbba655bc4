#include "io/msh_embedded.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <sdmesh/error.h>

namespace sdmesh::detail {
namespace {

std::uint64_t undirected(std::uint32_t a, std::uint32_t b) {
  return (static_cast<std::uint64_t>(std::min(a, b)) << 32) | std::max(a, b);
}

}  // namespace

void CurveNodeUse::add_element(int surface, const std::uint32_t* c, int n, const std::vector<int>& owner) {
  any_ = true;
  for (int k = 0; k < n; ++k) {
    const std::uint32_t a = c[k], b = c[(k + 1) % n];
    if (owner[a] != -1) continue;
    note(nodes_.try_emplace(a, -1).first->second, surface);
    if (owner[b] == -1 && a != b) note(edges_.try_emplace(undirected(a, b), -1).first->second, surface);
  }
}

int CurveNodeUse::edge(std::uint32_t a, std::uint32_t b) const {
  const auto it = edges_.find(undirected(a, b));
  return it == edges_.end() ? -1 : it->second;
}

int CurveNodeUse::node(std::uint32_t v) const {
  const auto it = nodes_.find(v);
  return it == nodes_.end() ? -1 : it->second;
}

void embed_free_entities(Model& model, const CurveNodeUse& use, const std::vector<std::string>& curve_name) {
  const std::size_t n_curves = model.curves.size();
  std::vector<char> bounds(n_curves, 0), on_curve(model.points.size(), 0);
  for (const Patch& p : model.patches)
    for (const Loop& l : p.loops)
      for (const CurveRef& r : l.curves) bounds[r.curve] = 1;
  for (const Curve& c : model.curves)
    for (std::uint32_t v : c.points) on_curve[v] = 1;
  auto line_of = [&](std::size_t c) { return c < model.source.curve_line.size() ? model.source.curve_line[c] : 0; };
  for (std::size_t c = 0; c < n_curves; ++c) {
    if (bounds[c]) continue;
    const std::vector<std::uint32_t>& pts = model.curves[c].points;
    if (pts.size() < 2) continue;
    int surface = -1;
    if (use.any()) {
      for (std::size_t k = 0; k + 1 < pts.size(); ++k) {
        const int s = use.edge(pts[k], pts[k + 1]);
        if (s == -1) continue;
        if (s == CurveNodeUse::kSeveral || (surface >= 0 && s != surface)) {
          throw InputError(model.source.file, line_of(c),
                           curve_name[c] + " bounds no surface, but the elements of two surfaces have its "
                                           "segments as edges; list it among the bounding curves of both");
        }
        surface = s;
      }
    } else {
      // No surface elements (a cloud): the patch of the owned point nearest the
      // curve's middle node, if it is no farther than the curve's longest segment.
      double longest = 0;
      for (std::size_t k = 0; k + 1 < pts.size(); ++k) {
        const Point3 &a = model.points[pts[k]], &b = model.points[pts[k + 1]];
        longest = std::max(longest, std::hypot(b.x - a.x, b.y - a.y, b.z - a.z));
      }
      const Point3& m = model.points[pts[pts.size() / 2]];
      double best = std::numeric_limits<double>::infinity();
      for (std::size_t v = 0; v < model.points.size(); ++v) {
        if (model.owner[v] < 0) continue;
        const Point3& q = model.points[v];
        const double d = std::hypot(q.x - m.x, q.y - m.y, q.z - m.z);
        if (d < best) best = d, surface = model.owner[v];
      }
      if (!(best <= longest)) surface = -1;
    }
    if (surface >= 0) model.patches[static_cast<std::size_t>(surface)].embedded.push_back(static_cast<std::uint32_t>(c));
  }
  if (!use.any()) return;
  for (std::uint32_t v = 0; v < model.points.size(); ++v) {
    if (model.owner[v] != -1 || on_curve[v]) continue;
    const int s = use.node(v);
    if (s >= 0) model.owner[v] = s;
  }
}

}  // namespace sdmesh::detail
