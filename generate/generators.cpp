// Built-in input generators (include/sdmesh/generate.h). Every coordinate is
// computed with +, -, *, / and sqrt only, and random numbers come from our own
// splitmix64, so a seed gives the same model on every platform and library version.
#include <sdmesh/generate.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include <sdmesh/error.h>

#include "generate/splitmix.h"

namespace sdmesh {
namespace {

using detail::SplitMix64;

/// The most points a generator may produce.
constexpr double kMaxPoints = 2e7;

struct Xy {
  double x, y;
};


double squared_distance_to_segment(Xy p, Xy a, Xy b) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double len2 = dx * dx + dy * dy;
  double t = len2 > 0 ? ((p.x - a.x) * dx + (p.y - a.y) * dy) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  const double ex = a.x + t * dx - p.x, ey = a.y + t * dy - p.y;
  return ex * ex + ey * ey;
}

/// Crossing-number test; only used for points at least 0.45*rho from every edge,
/// so its behaviour on the boundary does not matter.
bool inside_polygon(Xy p, const std::vector<Xy>& poly) {
  bool inside = false;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const Xy a = poly[j], b = poly[i];
    if ((a.y > p.y) != (b.y > p.y)) {
      const double x = a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y);
      if (p.x < x) inside = !inside;
    }
  }
  return inside;
}

double polygon_area(const std::vector<Xy>& poly) {
  double s = 0;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++)
    s += poly[j].x * poly[i].y - poly[i].x * poly[j].y;
  return 0.5 * s;
}

double polygon_perimeter(const std::vector<Xy>& poly) {
  double s = 0;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++)
    s += std::hypot(poly[i].x - poly[j].x, poly[i].y - poly[j].y);
  return s;
}

/// Number of pieces an edge of length len is cut into so that pieces are <= rho.
std::size_t n_pieces(double len, double rho) {
  return std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(len / rho)));
}

/// Appends the points of a closed polygon (counter-clockwise) at spacing <= rho as
/// one closed curve, owner -1. The polygon's corners are kept.
void add_closed_curve(Model& model, const std::vector<Xy>& poly, double rho) {
  Curve curve;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Xy a = poly[i], b = poly[(i + 1) % poly.size()];
    const std::size_t k = n_pieces(std::hypot(b.x - a.x, b.y - a.y), rho);
    for (std::size_t s = 0; s < k; ++s) {
      const double t = static_cast<double>(s) / static_cast<double>(k);
      curve.points.push_back(static_cast<std::uint32_t>(model.points.size()));
      model.points.push_back({a.x + (b.x - a.x) * t, a.y + (b.y - a.y) * t, 0.0});
      model.owner.push_back(-1);
    }
  }
  curve.points.push_back(curve.points.front());
  model.curves.push_back(std::move(curve));
}

void check_lattice_args(int n, double h, double n_points, const char* what) {
  if (n < 1) throw InputError("", 0, std::string(what) + ": n must be >= 1");
  if (!std::isfinite(h) || h <= 0)
    throw InputError("", 0, std::string(what) + ": h must be a finite number > 0");
  if (n_points > kMaxPoints)
    throw InputError("", 0, std::string(what) + ": n too large (more than 2e7 points)");
}

/// A model of one patch, tag 1, bounded by curve 0 used as written.
Model one_patch_model(const char* name) {
  Model model;
  model.source.file = name;
  Patch patch;
  patch.tag = 1;
  patch.loops.push_back(Loop{{CurveRef{0, false}}});
  model.patches.push_back(std::move(patch));
  return model;
}

}  // namespace

Model generate_plane_holes(double rho, std::uint64_t seed) {
  if (!std::isfinite(rho) || rho <= 0)
    throw InputError("", 0, "plane-holes: rho must be a finite number > 0");

  const double sqrt3_2 = std::sqrt(3.0) / 2;
  // A non-convex 7-gon in [0,1]x[0,1.2] (reflex corner at (0.78, 0.7)), counter-clockwise.
  const std::vector<Xy> outer = {{0, 0},       {1, 0},      {1, 0.8},  {0.78, 0.7},
                                 {0.92, 1.2}, {0.12, 1.2}, {0, 0.7}};
  // Holes, all given counter-clockwise; the loops use their curves reversed.
  std::vector<std::vector<Xy>> holes;
  holes.push_back({{0.16, 0.18}, {0.44, 0.2}, {0.3, 0.46}});  // triangle
  {
    // A square rotated by 30 degrees: corners at 30, 120, 210, 300 degrees.
    const Xy c{0.72, 0.32};
    const double r = 0.13;
    const std::array<Xy, 4> dir = {Xy{sqrt3_2, 0.5}, Xy{-0.5, sqrt3_2}, Xy{-sqrt3_2, -0.5},
                                   Xy{0.5, -sqrt3_2}};
    std::vector<Xy> sq;
    for (const Xy d : dir) sq.push_back({c.x + r * d.x, c.y + r * d.y});
    holes.push_back(std::move(sq));
  }
  {
    // A regular hexagon, corners at 0, 60, ..., 300 degrees.
    const Xy c{0.4, 0.85};
    const double r = 0.14;
    const std::array<Xy, 6> dir = {Xy{1, 0},   Xy{0.5, sqrt3_2},   Xy{-0.5, sqrt3_2},
                                   Xy{-1, 0}, Xy{-0.5, -sqrt3_2}, Xy{0.5, -sqrt3_2}};
    std::vector<Xy> hex;
    for (const Xy d : dir) hex.push_back({c.x + r * d.x, c.y + r * d.y});
    holes.push_back(std::move(hex));
  }

  // Estimate the size in doubles first, so a tiny rho cannot overflow anything.
  double area = polygon_area(outer), perimeter = polygon_perimeter(outer);
  for (const auto& h : holes) {
    area -= polygon_area(h);
    perimeter += polygon_perimeter(h);
  }
  const double bbox_w = 1.0, bbox_h = 1.2;
  const double estimate = area / (rho * rho) + perimeter / rho;
  if (!(estimate <= kMaxPoints))
    throw InputError("", 0, "plane-holes: rho too small (more than 2e7 points)");

  // Interior grid: nx * ny cells over the bounding box, cell size <= rho.
  const std::size_t nx = n_pieces(bbox_w, rho), ny = n_pieces(bbox_h, rho);
  const double hx = bbox_w / static_cast<double>(nx), hy = bbox_h / static_cast<double>(ny);
  // Jitter < half a cell, so interior points stay in their cells and are distinct.
  const double jitter = 0.25 * std::min({rho, hx, hy});

  Model model;
  model.source.file = "plane-holes";
  // Each polygon edge of length len gets ceil(len / rho) <= len / rho + 1 points.
  std::size_t n_corners = outer.size();
  for (const auto& h : holes) n_corners += h.size();
  const std::size_t n_boundary = static_cast<std::size_t>(perimeter / rho) + n_corners;
  model.points.reserve(n_boundary + nx * ny);
  model.owner.reserve(n_boundary + nx * ny);

  add_closed_curve(model, outer, rho);
  for (const auto& h : holes) add_closed_curve(model, h, rho);

  Patch patch;
  patch.tag = 1;
  patch.loops.push_back(Loop{{CurveRef{0, false}}});
  for (std::uint32_t c = 1; c <= holes.size(); ++c) patch.loops.push_back(Loop{{CurveRef{c, true}}});
  model.patches.push_back(std::move(patch));

  // The polygon edges; the boundary segments lie on them, so the distance to the
  // boundary is the distance to these edges.
  std::vector<std::array<Xy, 2>> edges;
  auto add_edges = [&edges](const std::vector<Xy>& poly) {
    for (std::size_t i = 0; i < poly.size(); ++i) edges.push_back({poly[i], poly[(i + 1) % poly.size()]});
  };
  add_edges(outer);
  for (const auto& h : holes) add_edges(h);

  // Coarse buckets of about 8 x 8 grid cells, each with a mask of the edges that
  // come within min_dist of it. Points in a bucket without near edges are all on
  // the same side of the boundary, so inside-ness is decided once per bucket.
  const double min_dist = 0.45 * rho;
  const std::size_t bucket = 8;
  const std::size_t bx = (nx + bucket - 1) / bucket, by = (ny + bucket - 1) / bucket;
  const double bw = hx * bucket, bh = hy * bucket;
  std::vector<std::uint32_t> near_edges(bx * by, 0);
  std::vector<std::int8_t> bucket_inside(bx * by, -1);  // -1: not yet known
  const double half_diag = 0.5 * std::hypot(bw, bh);
  // Every point of a bucket lies within half_diag of its centre (jitter < half a cell).
  const double reach = min_dist + half_diag;
  const auto clamp_index = [](double v, std::size_t n) {
    return static_cast<std::size_t>(std::clamp(v, 0.0, static_cast<double>(n - 1)));
  };
  // 20 edges: the masks fit in 32 bits.
  for (std::size_t e = 0; e < edges.size(); ++e) {
    const Xy a = edges[e][0], b = edges[e][1];
    // Only buckets meeting the edge's bounding box grown by reach can be near it.
    const std::size_t i0 = clamp_index((std::min(a.x, b.x) - reach) / bw, bx);
    const std::size_t i1 = clamp_index((std::max(a.x, b.x) + reach) / bw, bx);
    const std::size_t j0 = clamp_index((std::min(a.y, b.y) - reach) / bh, by);
    const std::size_t j1 = clamp_index((std::max(a.y, b.y) + reach) / bh, by);
    for (std::size_t j = j0; j <= j1; ++j)
      for (std::size_t i = i0; i <= i1; ++i) {
        const Xy c{(static_cast<double>(i) + 0.5) * bw, (static_cast<double>(j) + 0.5) * bh};
        if (squared_distance_to_segment(c, a, b) <= reach * reach) near_edges[j * bx + i] |= 1u << e;
      }
  }

  auto in_domain = [&](Xy p) {
    if (!inside_polygon(p, outer)) return false;
    for (const auto& h : holes)
      if (inside_polygon(p, h)) return false;
    return true;
  };

  SplitMix64 rng(seed);
  const double min_dist2 = min_dist * min_dist;
  for (std::size_t j = 0; j < ny; ++j) {
    for (std::size_t i = 0; i < nx; ++i) {
      // Two draws per cell whether or not the point is kept, so the stream is fixed.
      const double jx = (2 * rng.uniform() - 1) * jitter;
      const double jy = (2 * rng.uniform() - 1) * jitter;
      const Xy p{(static_cast<double>(i) + 0.5) * hx + jx, (static_cast<double>(j) + 0.5) * hy + jy};
      const std::size_t b = (j / bucket) * bx + i / bucket;
      const std::uint32_t mask = near_edges[b];
      bool keep;
      if (mask == 0) {
        if (bucket_inside[b] < 0) bucket_inside[b] = in_domain(p) ? 1 : 0;
        keep = bucket_inside[b] == 1;
      } else {
        keep = true;
        for (std::size_t e = 0; e < edges.size() && keep; ++e)
          if ((mask >> e) & 1u) keep = squared_distance_to_segment(p, edges[e][0], edges[e][1]) >= min_dist2;
        keep = keep && in_domain(p);
      }
      if (keep) {
        model.points.push_back({p.x, p.y, 0.0});
        model.owner.push_back(0);
      }
    }
  }
  return model;
}

Model generate_square_lattice(int n, double h) {
  const double side = static_cast<double>(n) + 1;
  check_lattice_args(n, h, side * side, "square-lattice");
  const std::size_t m = static_cast<std::size_t>(n) + 1;  // points per row
  Model model = one_patch_model("square-lattice");
  model.points.reserve(m * m);
  model.owner.reserve(m * m);
  for (std::size_t j = 0; j < m; ++j)
    for (std::size_t i = 0; i < m; ++i) {
      model.points.push_back({static_cast<double>(i) * h, static_cast<double>(j) * h, 0.0});
      const bool border = i == 0 || j == 0 || i == m - 1 || j == m - 1;
      model.owner.push_back(border ? -1 : 0);
    }
  // The border counter-clockwise from the origin: bottom, right, top, left.
  const auto id = [m](std::size_t i, std::size_t j) { return static_cast<std::uint32_t>(j * m + i); };
  Curve border;
  border.points.reserve(4 * (m - 1) + 1);
  for (std::size_t i = 0; i < m - 1; ++i) border.points.push_back(id(i, 0));
  for (std::size_t j = 0; j < m - 1; ++j) border.points.push_back(id(m - 1, j));
  for (std::size_t i = m - 1; i > 0; --i) border.points.push_back(id(i, m - 1));
  for (std::size_t j = m - 1; j > 0; --j) border.points.push_back(id(0, j));
  border.points.push_back(id(0, 0));
  model.curves.push_back(std::move(border));
  return model;
}

Model generate_hex_lattice(int n, double h) {
  const double nd = static_cast<double>(n);
  check_lattice_args(n, h, 3 * nd * (nd + 1) + 1, "hex-lattice");
  // Axial coordinates (i, j): point h*(i + j/2, j*sqrt(3)/2); the hexagon of side n
  // is |i| <= n, |j| <= n, |i + j| <= n, and its perimeter is where one of them is n.
  // Points go row by row (j from -n to n, i increasing); row j holds i from
  // first_i(j), and row_start[j + n] is the index of its first point.
  const auto first_i = [n](int j) { return std::max(-n, -n - j); };
  std::vector<std::uint32_t> row_start(2 * static_cast<std::size_t>(n) + 1);
  const auto index = [&](int i, int j) {
    return row_start[static_cast<std::size_t>(j + n)] + static_cast<std::uint32_t>(i - first_i(j));
  };
  const double y_step = h * (std::sqrt(3.0) / 2);

  Model model = one_patch_model("hex-lattice");
  const std::size_t count = 3 * static_cast<std::size_t>(n) * (n + 1) + 1;
  model.points.reserve(count);
  model.owner.reserve(count);
  for (int j = -n; j <= n; ++j) {
    row_start[static_cast<std::size_t>(j + n)] = static_cast<std::uint32_t>(model.points.size());
    for (int i = first_i(j); i <= std::min(n, n - j); ++i) {
      model.points.push_back({h * (i + 0.5 * j), y_step * j, 0.0});
      const bool border = std::abs(i) == n || std::abs(j) == n || std::abs(i + j) == n;
      model.owner.push_back(border ? -1 : 0);
    }
  }

  // The perimeter counter-clockwise from corner (n, 0): six sides of n steps each.
  const std::array<std::array<int, 2>, 6> steps = {
      {{-1, 1}, {-1, 0}, {0, -1}, {1, -1}, {1, 0}, {0, 1}}};
  Curve border;
  border.points.reserve(6 * static_cast<std::size_t>(n) + 1);
  int i = n, j = 0;
  for (const auto& s : steps)
    for (int k = 0; k < n; ++k) {
      border.points.push_back(index(i, j));
      i += s[0];
      j += s[1];
    }
  border.points.push_back(border.points.front());
  model.curves.push_back(std::move(border));
  return model;
}

}  // namespace sdmesh
