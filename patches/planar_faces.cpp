#include "patches/planar_faces.h"

#include <algorithm>
#include <numeric>

#include "core/predicates.h"

namespace sdmesh::detail {

PlanarFaces planar_faces(const std::vector<Point3>& points, const std::vector<std::array<std::uint32_t, 2>>& segments) {
  const std::uint32_t n = static_cast<std::uint32_t>(points.size());
  const std::uint32_t H = static_cast<std::uint32_t>(2 * segments.size());
  // Half-edge h = 2 j + d runs segment j from its end d to its other end.
  const auto from = [&](std::uint32_t h) { return segments[h >> 1][h & 1]; };
  const auto to = [&](std::uint32_t h) { return segments[h >> 1][1 - (h & 1)]; };
  std::vector<std::uint32_t> first(n + 1, 0), out(H), pos(H);
  for (std::uint32_t h = 0; h < H; ++h) ++first[from(h) + 1];
  for (std::uint32_t v = 0; v < n; ++v) first[v + 1] += first[v];
  {
    std::vector<std::uint32_t> fill(first.begin(), first.end() - 1);
    for (std::uint32_t h = 0; h < H; ++h) out[fill[from(h)]++] = h;
  }
  for (std::uint32_t v = 0; v < n; ++v) {
    const Vec2 V{points[v].x, points[v].y};
    const auto upper = [&](std::uint32_t h) {
      const Point3& W = points[to(h)];
      return W.y > V.y || (W.y == V.y && W.x > V.x);  // the direction's angle in [0, pi)
    };
    std::sort(out.begin() + first[v], out.begin() + first[v + 1], [&](std::uint32_t a, std::uint32_t b) {
      const bool ua = upper(a), ub = upper(b);
      if (ua != ub) return ua;
      const int o = orient2d(V, {points[to(a)].x, points[to(a)].y}, {points[to(b)].x, points[to(b)].y});
      return o != 0 ? o > 0 : a < b;
    });
    for (std::uint32_t k = first[v]; k < first[v + 1]; ++k) pos[out[k]] = k;
  }
  // The face left of u -> v goes on by the segment just clockwise of v -> u at v.
  const auto next = [&](std::uint32_t h) {
    const std::uint32_t v = to(h), k = pos[h ^ 1u];
    return out[k == first[v] ? first[v + 1] - 1 : k - 1];
  };
  const auto degree = [&](std::uint32_t v) { return first[v + 1] - first[v]; };

  // Components (for telling a component's own faces from those around it).
  std::vector<std::uint32_t> component(n, ~std::uint32_t{0});
  std::uint32_t n_components = 0;
  for (std::uint32_t v0 = 0; v0 < n; ++v0) {
    if (degree(v0) == 0 || component[v0] != ~std::uint32_t{0}) continue;
    std::vector<std::uint32_t> stack{v0};
    component[v0] = n_components;
    while (!stack.empty()) {
      const std::uint32_t v = stack.back();
      stack.pop_back();
      for (std::uint32_t k = first[v]; k < first[v + 1]; ++k)
        if (component[to(out[k])] == ~std::uint32_t{0}) component[to(out[k])] = n_components, stack.push_back(to(out[k]));
    }
    ++n_components;
  }

  // Chains: from each vertex where other than two segments meet, along vertices of
  // two; then the closed chains of components without such a vertex.
  PlanarFaces faces;
  std::vector<std::uint32_t> chain_of(segments.size(), ~std::uint32_t{0});
  std::vector<std::uint8_t> chain_forward(segments.size(), 0);  // the chain runs the segment a -> b
  const auto walk = [&](std::uint32_t h0) {
    const std::uint32_t c = static_cast<std::uint32_t>(faces.chains.size());
    Curve curve;
    curve.points.push_back(from(h0));
    std::uint32_t h = h0;
    for (;;) {
      chain_of[h >> 1] = c;
      chain_forward[h >> 1] = (h & 1) == 0;
      curve.points.push_back(to(h));
      const std::uint32_t v = to(h);
      if (degree(v) != 2 || v == curve.points.front()) break;
      h = out[first[v]] == (h ^ 1u) ? out[first[v] + 1] : out[first[v]];
    }
    faces.chains.push_back(std::move(curve));
    faces.chain_segment.push_back(h0 >> 1);
  };
  for (std::uint32_t v = 0; v < n; ++v)
    if (degree(v) != 2)
      for (std::uint32_t k = first[v]; k < first[v + 1]; ++k)
        if (chain_of[out[k] >> 1] == ~std::uint32_t{0}) walk(out[k]);
  for (std::uint32_t j = 0; j < segments.size(); ++j)
    if (chain_of[j] == ~std::uint32_t{0}) walk(2 * j);

  // Cycles, each from its first half-edge that starts a use of a chain.
  std::vector<std::uint32_t> cycle_of(H, ~std::uint32_t{0});
  const auto starts_chain = [&](std::uint32_t h) {
    const Curve& c = faces.chains[chain_of[h >> 1]];
    const bool forward = ((h & 1) == 0) == (chain_forward[h >> 1] != 0);
    return from(h) == (forward ? c.points.front() : c.points.back());
  };
  for (std::uint32_t h0 = 0; h0 < H; ++h0) {
    if (cycle_of[h0] != ~std::uint32_t{0}) continue;
    // Find a start of a chain on h0's cycle.
    std::uint32_t start = h0;
    while (!starts_chain(start)) start = next(start);
    PlanarCycle cycle;
    cycle.component = component[from(start)];
    cycle.first_segment = start >> 1;
    const std::uint32_t id = static_cast<std::uint32_t>(faces.cycles.size());
    const Point3& o = points[from(start)];
    std::uint32_t h = start;
    do {
      cycle_of[h] = id;
      cycle.points.push_back(from(h));
      if (starts_chain(h)) {
        const bool forward = ((h & 1) == 0) == (chain_forward[h >> 1] != 0);
        cycle.loop.curves.push_back(CurveRef{chain_of[h >> 1], !forward});
      }
      const Point3 &p = points[from(h)], &q = points[to(h)];
      cycle.signed_area += ((p.x - o.x) * (q.y - o.y) - (q.x - o.x) * (p.y - o.y)) / 2;
      h = next(h);
    } while (h != start);
    cycle.points.push_back(from(start));
    faces.cycles.push_back(std::move(cycle));
  }
  faces.chain_sides.resize(faces.chains.size());
  for (std::uint32_t c = 0; c < faces.chains.size(); ++c) {
    const std::uint32_t j = faces.chain_segment[c];
    const std::uint32_t h = 2 * j + (chain_forward[j] ? 0 : 1);
    faces.chain_sides[c] = {cycle_of[h], cycle_of[h ^ 1u]};
  }
  return faces;
}

// The convex hull of the points, counter-clockwise, with the points on its sides
// (so that no side passes through a point): Andrew's monotone chain on the exact
// orient2d, ties by index.
std::vector<std::uint32_t> convex_hull(const std::vector<Point3>& points) {
  std::vector<std::uint32_t> order(points.size());
  for (std::uint32_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
    return points[a].x != points[b].x ? points[a].x < points[b].x
                                      : (points[a].y != points[b].y ? points[a].y < points[b].y : a < b);
  });
  const auto turn = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    return orient2d({points[a].x, points[a].y}, {points[b].x, points[b].y}, {points[c].x, points[c].y});
  };
  std::vector<std::uint32_t> hull;
  for (int pass = 0; pass < 2; ++pass) {
    const std::size_t floor = hull.size();
    for (std::size_t k = 0; k < order.size(); ++k) {
      const std::uint32_t p = pass == 0 ? order[k] : order[order.size() - 1 - k];
      while (hull.size() >= floor + 2 && turn(hull[hull.size() - 2], hull.back(), p) < 0) hull.pop_back();
      hull.push_back(p);
    }
    hull.pop_back();  // the last point starts the other chain
  }
  return hull;
}

}  // namespace sdmesh::detail
