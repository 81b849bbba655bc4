// The surfaces of the paper's section 6 as multipatch models (include/sdmesh/generate.h).
// As in the paper, points lie equidistantly on parallel circles (flat faces: on grids)
// at mesh size about rho. Each surface is cut into patches along seam curves whose
// points are created once and shared by index; loops run counter-clockwise seen from
// the outward normal. Every layout is counted (O(rows)) before anything is allocated,
// so the size limit is checked first and every vector is reserved once.
// Coordinates use std::cos and std::sin, so they may differ in the last bit between
// C libraries; the combinatorics (counts, owners, curves) do not.
#include <sdmesh/error.h>
#include <sdmesh/generate.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace sdmesh {
namespace {

/// The most points a generator may produce.
constexpr double kMaxPoints = 2e7;
constexpr double kPi = 3.14159265358979323846;
constexpr double kTwoPi = 2 * kPi;
/// Patches around the axis of every cylinder and of the sphere cap.
constexpr std::uint32_t kSectors = 3;

/// Throws unless rho is a finite number in (0, max_rho]; max_rho is spelled for the message.
void check_rho(double rho, double max_rho, const char* max_text, const char* what) {
  if (!std::isfinite(rho) || rho <= 0 || rho > max_rho)
    throw InputError("", 0,
                     std::string(what) + ": rho must be a finite number in (0, " + max_text + "]");
}

/// Throws when the exact point count n exceeds kMaxPoints.
void check_size(double n, const char* what) {
  if (!(n <= kMaxPoints))
    throw InputError("", 0, std::string(what) + ": rho too small (more than 2e7 points)");
}

/// The same for an estimate (area / rho^2, a little below the exact count),
/// checked before the layout is counted so that a tiny rho allocates nothing; the
/// slack leaves the decision near the limit to the exact count.
void check_estimate(double n, const char* what) { check_size(0.5 * n, what); }

/// The number of pieces of length <= rho a length is cut into, rounded up to a
/// multiple of `multiple` (at least one multiple). Callers have bounded len / rho.
std::uint32_t pieces(double len, double rho, std::uint32_t multiple = 1) {
  const double k = std::ceil(len / (rho * multiple));
  return multiple * std::max<std::uint32_t>(1, static_cast<std::uint32_t>(k));
}

CurveRef fwd(std::uint32_t c) { return CurveRef{c, false}; }
CurveRef rev(std::uint32_t c) { return CurveRef{c, true}; }

/// Collects points, curves and patches; patch p gets tag p + 1.
class Builder {
 public:
  Builder(const char* name, std::size_t n_points, std::size_t n_curves, std::size_t n_patches) {
    model_.source.file = name;
    model_.points.reserve(n_points);
    model_.owner.reserve(n_points);
    model_.curves.reserve(n_curves);
    model_.patches.resize(n_patches);
    for (std::size_t p = 0; p < n_patches; ++p) model_.patches[p].tag = static_cast<int>(p) + 1;
  }

  std::uint32_t point(double x, double y, double z, int owner) {
    model_.points.push_back({x, y, z});
    model_.owner.push_back(owner);
    return static_cast<std::uint32_t>(model_.points.size() - 1);
  }

  /// Adds a curve and returns its 0-based index.
  std::uint32_t curve(std::vector<std::uint32_t> points) {
    model_.curves.push_back(Curve{std::move(points)});
    return static_cast<std::uint32_t>(model_.curves.size() - 1);
  }

  void add_loop(std::size_t patch, std::vector<CurveRef> refs) {
    model_.patches[patch].loops.push_back(Loop{std::move(refs)});
  }

  Model finish() { return std::move(model_); }

 private:
  Model model_;
};

/// Appends n points at angles 2*pi*(k + phase)/n, k = 0..n-1, on the circle of the
/// given radius around the z axis at height z; owner_of(k) is point k's owner.
/// Returns the index of point 0 (point k is that + k).
template <class OwnerOf>
std::uint32_t add_ring(Builder& b, std::uint32_t n, double phase, double radius, double z,
                       OwnerOf owner_of) {
  std::uint32_t first = 0;
  for (std::uint32_t k = 0; k < n; ++k) {
    const double a = kTwoPi * (k + phase) / n;
    const std::uint32_t i = b.point(radius * std::cos(a), radius * std::sin(a), z, owner_of(k));
    if (k == 0) first = i;
  }
  return first;
}

/// Rings added one after another: point k of ring j is start[j] + k mod n[j].
struct Rings {
  std::vector<std::uint32_t> start, n;

  std::uint32_t at(std::size_t j, std::uint32_t k) const { return start[j] + k % n[j]; }
  /// The points k0, k0 + 1, ..., k1 of ring j (k1 may be n[j]: back to point 0).
  std::vector<std::uint32_t> arc(std::size_t j, std::uint32_t k0, std::uint32_t k1) const {
    std::vector<std::uint32_t> pts;
    pts.reserve(k1 - k0 + 1);
    for (std::uint32_t k = k0; k <= k1; ++k) pts.push_back(at(j, k));
    return pts;
  }
};

/// The seams and rims of a cylinder in kSectors patches: sector s spans angles
/// [s, s + 1] * 2*pi / kSectors, bounded by bottom[s], seam[s + 1], top[s], seam[s].
struct CylinderCurves {
  std::array<std::uint32_t, kSectors> bottom{}, top{}, seam{};
};

/// A cylinder of the given radius around the z axis from z0 to z1: n_rows + 1 rings
/// of n points (n a multiple of kSectors), sector s owned by patch first_patch + s.
/// The bottom and top rings are curve points (arcs running with the angle); the
/// loops of the sectors are set here: (angle, z) is positively oriented, so the
/// loop is bottom forward, right seam up, top backward, left seam down.
CylinderCurves add_cylinder(Builder& b, double radius, double z0, double z1, std::uint32_t n,
                            std::uint32_t n_rows, std::uint32_t first_patch) {
  const std::uint32_t m = n / kSectors;
  Rings rings;
  rings.start.reserve(n_rows + 1);
  rings.n.assign(n_rows + 1, n);
  for (std::uint32_t j = 0; j <= n_rows; ++j) {
    const double z = j == n_rows ? z1 : z0 + (z1 - z0) * j / n_rows;
    const bool rim = j == 0 || j == n_rows;
    rings.start.push_back(add_ring(b, n, 0.0, radius, z, [&](std::uint32_t k) {
      return rim || k % m == 0 ? -1 : static_cast<int>(first_patch + k / m);
    }));
  }
  CylinderCurves c;
  for (std::uint32_t s = 0; s < kSectors; ++s) {
    c.bottom[s] = b.curve(rings.arc(0, s * m, (s + 1) * m));
    c.top[s] = b.curve(rings.arc(n_rows, s * m, (s + 1) * m));
    std::vector<std::uint32_t> pts;
    pts.reserve(n_rows + 1);
    for (std::uint32_t j = 0; j <= n_rows; ++j) pts.push_back(rings.at(j, s * m));
    c.seam[s] = b.curve(std::move(pts));
  }
  for (std::uint32_t s = 0; s < kSectors; ++s)
    b.add_loop(first_patch + s,
               {fwd(c.bottom[s]), fwd(c.seam[(s + 1) % kSectors]), rev(c.top[s]), rev(c.seam[s])});
  return c;
}

/// A meridian profile of a surface of revolution: radius and height at t in [0, 1].
struct RadiusZ {
  double radius, z;
};

/// Ring sizes of a one-patch cap of revolution inside a rim: ring i = 1..n_rows-1
/// lies at profile(i / n_rows) and gets ceil(2*pi*radius / rho) points, at least 3.
template <class Profile>
std::vector<std::uint32_t> cap_ring_sizes(std::uint32_t n_rows, double rho, Profile profile) {
  std::vector<std::uint32_t> sizes;
  sizes.reserve(n_rows);
  for (std::uint32_t i = 1; i < n_rows; ++i) {
    const double t = static_cast<double>(i) / n_rows;
    sizes.push_back(std::max<std::uint32_t>(3, pieces(kTwoPi * profile(t).radius, rho)));
  }
  return sizes;
}

std::size_t sum(const std::vector<std::uint32_t>& v) {
  std::size_t s = 0;
  for (const std::uint32_t x : v) s += x;
  return s;
}

/// The rings of a cap (sizes from cap_ring_sizes) and its pole profile(1), all owned
/// by patch; every second ring is turned by half a step, so neighbouring rings
/// interleave. The rim ring and the cap's loop belong to the caller.
template <class Profile>
void add_cap(Builder& b, const std::vector<std::uint32_t>& sizes, int patch, Profile profile) {
  const double n_rows = static_cast<double>(sizes.size() + 1);
  for (std::size_t i = 1; i <= sizes.size(); ++i) {
    const RadiusZ q = profile(static_cast<double>(i) / n_rows);
    add_ring(b, sizes[i - 1], i % 2 == 1 ? 0.5 : 0.0, q.radius, q.z,
             [patch](std::uint32_t) { return patch; });
  }
  b.point(0.0, 0.0, profile(1.0).z, patch);
}

// ---------------------------------------------------------------------------
// The sphere cap: rows at polar angles alpha_i = i * dalpha, i = 1..n_rows, where
// dalpha = alpha_max / ceil(alpha_max / rho); the spacing along each row is
// rho^2 / dalpha (>= rho), so that the density is 1 / rho^2 whatever the rounding
// of the row count: the triangle count then changes smoothly with rho, and
// sphere_cap_rho_for_triangles() can hit a target closely.

constexpr double kCapAngle = kPi / 3;  // 60 degrees

/// Ring sizes of the sphere cap, rows 1..n_rows (the last is the rim); each a
/// multiple of kSectors. Precondition: rho validated (at most about 1e4 rows).
std::vector<std::uint32_t> sphere_cap_rings(double rho) {
  const std::uint32_t n_rows = pieces(kCapAngle, rho);
  const double dalpha = kCapAngle / n_rows;
  const double spacing = rho * rho / dalpha;
  std::vector<std::uint32_t> sizes;
  sizes.reserve(n_rows);
  for (std::uint32_t i = 1; i <= n_rows; ++i)
    sizes.push_back(pieces(kTwoPi * std::sin(i * dalpha), spacing, kSectors));
  return sizes;
}

/// 2n - b - 2 for the sphere cap's ring sizes: the triangles of a disk with n points, b on the rim.
double sphere_cap_triangles(const std::vector<std::uint32_t>& sizes) {
  const double n = 1.0 + static_cast<double>(sum(sizes));
  return 2 * n - sizes.back() - 2;
}

}  // namespace

Model generate_torus(double rho) {
  const char* what = "torus";
  check_rho(rho, 1.0, "1", what);
  constexpr double kR = 2, kr = 1;                   // major and minor radius
  constexpr std::uint32_t kAround = 4, kAcross = 2;  // patches in theta and in phi
  check_estimate(4 * kPi * kPi * kR * kr / (rho * rho), what);

  // Ring j is the parallel at phi_j = 2*pi*j / n_rings: centre-line distance
  // R + r cos(phi), height r sin(phi). Rings 0 and n_rings/2 (outer and inner
  // equator) are seams; in every ring the points at k = multiples of n/kAround lie
  // on the meridian seams.
  const std::uint32_t n_rings = pieces(kTwoPi * kr, rho, kAcross);
  const std::uint32_t band = n_rings / kAcross;
  Rings rings;
  rings.n.reserve(n_rings);
  for (std::uint32_t j = 0; j < n_rings; ++j) {
    const double phi = kTwoPi * j / n_rings;
    rings.n.push_back(pieces(kTwoPi * (kR + kr * std::cos(phi)), rho, kAround));
  }
  const std::size_t n_points = sum(rings.n);
  check_size(static_cast<double>(n_points), what);

  Builder b(what, n_points, 2 * kAround * kAcross, kAround * kAcross);
  rings.start.reserve(n_rings);
  for (std::uint32_t j = 0; j < n_rings; ++j) {
    const double phi = kTwoPi * j / n_rings;
    const std::uint32_t m = rings.n[j] / kAround;
    const bool seam = j % band == 0;
    const std::uint32_t first_patch = (j / band) * kAround;
    rings.start.push_back(add_ring(
        b, rings.n[j], 0.0, kR + kr * std::cos(phi), kr * std::sin(phi), [&](std::uint32_t k) {
          return seam || k % m == 0 ? -1 : static_cast<int>(first_patch + k / m);
        }));
  }
  // Curves 0..7: parallel arcs, ring jb = sp * band, theta sector st, theta increasing.
  // Curves 8..15: meridian arcs at theta sector boundary st, from ring sp * band up to
  // ring (sp + 1) * band (mod n_rings), phi increasing.
  const auto parallel = [&](std::uint32_t sp, std::uint32_t st) {
    return sp % kAcross * kAround + st % kAround;
  };
  const auto meridian = [&](std::uint32_t sp, std::uint32_t st) {
    return kAround * kAcross + parallel(sp, st);
  };
  for (std::uint32_t sp = 0; sp < kAcross; ++sp)
    for (std::uint32_t st = 0; st < kAround; ++st) {
      const std::uint32_t m = rings.n[sp * band] / kAround;
      b.curve(rings.arc(sp * band, st * m, (st + 1) * m));
    }
  for (std::uint32_t sp = 0; sp < kAcross; ++sp)
    for (std::uint32_t st = 0; st < kAround; ++st) {
      std::vector<std::uint32_t> pts;
      pts.reserve(band + 1);
      for (std::uint32_t j = sp * band; j <= (sp + 1) * band; ++j) {
        const std::uint32_t jj = j % n_rings;
        pts.push_back(rings.at(jj, st * (rings.n[jj] / kAround)));
      }
      b.curve(std::move(pts));
    }
  // (theta, phi) is positively oriented: the cross product of the partial
  // derivatives is the outward normal, so loops run counter-clockwise in (theta, phi).
  for (std::uint32_t sp = 0; sp < kAcross; ++sp)
    for (std::uint32_t st = 0; st < kAround; ++st)
      b.add_loop(sp * kAround + st, {fwd(parallel(sp, st)), fwd(meridian(sp, st + 1)),
                                     rev(parallel(sp + 1, st)), rev(meridian(sp, st))});
  return b.finish();
}

Model generate_cylinder_sphere(double rho) {
  const char* what = "cylinder-sphere";
  check_rho(rho, 0.5, "0.5", what);
  constexpr double kHeight = 2;
  // The cap: sphere of radius 1.25 centred at z = 1.25, so that it meets the
  // cylinder's top circle (radius 1, z = 2) at polar angle asin(0.8).
  constexpr double kRs = 1.25, kCentre = 1.25;
  const double alpha_max = std::atan2(0.8, 0.6);
  check_estimate((kTwoPi * kHeight + kTwoPi * kRs * kRs * 0.4) / (rho * rho), what);

  const std::uint32_t n = pieces(kTwoPi, rho, kSectors);
  const std::uint32_t n_rows = pieces(kHeight, rho);
  const auto profile = [&](double t) {
    const double a = alpha_max * (1 - t);
    return RadiusZ{kRs * std::sin(a), kCentre + kRs * std::cos(a)};
  };
  const std::vector<std::uint32_t> cap = cap_ring_sizes(pieces(kRs * alpha_max, rho), rho, profile);
  const std::size_t n_points = std::size_t{n} * (n_rows + 1) + sum(cap) + 1;
  check_size(static_cast<double>(n_points), what);

  Builder b(what, n_points, 3 * kSectors, kSectors + 1);
  const CylinderCurves c = add_cylinder(b, 1.0, 0.0, kHeight, n, n_rows, 0);
  add_cap(b, cap, kSectors, profile);
  // Seen from above the cap's rim runs counter-clockwise with the angle.
  b.add_loop(kSectors, {fwd(c.top[0]), fwd(c.top[1]), fwd(c.top[2])});
  return b.finish();
}

Model generate_cylinder_cuboid(double rho) {
  const char* what = "cylinder-cuboid";
  check_rho(rho, 0.25, "0.25", what);
  const std::array<double, 3> lo = {-1.25, -1, -1}, hi = {1.25, 1, 0};
  constexpr double kRadius = 0.5, kTop = 1;  // the cylinder, from z = 0 (the box top) up
  // Grid points of the top face nearer than this to the hole's circle are dropped.
  const double clearance = kRadius + 0.6 * rho;
  check_estimate(22 / (rho * rho), what);

  const std::array<std::uint32_t, 3> edge_pieces = {
      pieces(hi[0] - lo[0], rho), pieces(hi[1] - lo[1], rho), pieces(hi[2] - lo[2], rho)};
  const std::uint32_t n = pieces(kTwoPi * kRadius, rho, kSectors);
  const std::uint32_t n_rows = pieces(kTop, rho);
  const auto lid_profile = [&](double t) { return RadiusZ{kRadius * (1 - t), kTop}; };
  const std::vector<std::uint32_t> lid = cap_ring_sizes(pieces(kRadius, rho), rho, lid_profile);

  // A face is the rectangle from corner o along axes u then v with u x v outward,
  // so its loop o, o+u, o+u+v, o+v is counter-clockwise seen from outside. Corner
  // bit a is set when the corner is at hi[a].
  struct Face {
    std::uint32_t o, u, v;  // corner bits, axis, axis
  };
  const std::array<Face, 6> faces = {{{4, 0, 1},    // top, z = hi: x then y
                                      {0, 1, 0},    // bottom, z = lo: y then x
                                      {0, 0, 2},    // front, y = lo: x then z
                                      {2, 2, 0},    // back, y = hi: z then x
                                      {0, 2, 1},    // left, x = lo: z then y
                                      {1, 1, 2}}};  // right, x = hi: y then z
  const auto grid = [&](const Face& f, std::uint32_t i, std::uint32_t j) {
    std::array<double, 3> p;
    for (std::uint32_t a = 0; a < 3; ++a) p[a] = (f.o >> a) & 1 ? hi[a] : lo[a];
    p[f.u] = lo[f.u] + (hi[f.u] - lo[f.u]) * i / edge_pieces[f.u];
    p[f.v] = lo[f.v] + (hi[f.v] - lo[f.v]) * j / edge_pieces[f.v];
    return p;
  };
  const auto keep = [&](std::size_t face, const std::array<double, 3>& p) {
    return face != 0 || p[0] * p[0] + p[1] * p[1] >= clearance * clearance;
  };

  std::size_t n_points = 8 + std::size_t{n} * (n_rows + 1) + sum(lid) + 1;
  for (std::uint32_t a = 0; a < 3; ++a) n_points += 4 * std::size_t{edge_pieces[a] - 1};
  for (std::size_t f = 0; f < faces.size(); ++f)
    for (std::uint32_t j = 1; j < edge_pieces[faces[f].v]; ++j)
      for (std::uint32_t i = 1; i < edge_pieces[faces[f].u]; ++i)
        n_points += keep(f, grid(faces[f], i, j));
  check_size(static_cast<double>(n_points), what);

  constexpr std::uint32_t kCylinder = 6, kLid = kCylinder + kSectors;
  Builder b(what, n_points, 12 + 3 * kSectors, kLid + 1);
  const CylinderCurves c = add_cylinder(b, kRadius, 0.0, kTop, n, n_rows, kCylinder);
  add_cap(b, lid, kLid, lid_profile);
  b.add_loop(kLid, {fwd(c.top[0]), fwd(c.top[1]), fwd(c.top[2])});

  std::array<std::uint32_t, 8> corner;
  for (std::uint32_t k = 0; k < 8; ++k)
    corner[k] = b.point(k & 1 ? hi[0] : lo[0], k & 2 ? hi[1] : lo[1], k & 4 ? hi[2] : lo[2], -1);
  // Each box edge becomes a curve the first time a face walks it; the other face
  // walks it the other way and uses it reversed.
  std::array<std::array<int, 8>, 8> edge_curve;
  for (auto& row : edge_curve) row.fill(-1);
  const auto edge = [&](std::uint32_t from, std::uint32_t to) {
    if (edge_curve[to][from] >= 0) return rev(static_cast<std::uint32_t>(edge_curve[to][from]));
    const std::uint32_t axis = (from ^ to) == 1 ? 0 : (from ^ to) == 2 ? 1 : 2;
    const std::uint32_t k = edge_pieces[axis];
    std::array<double, 3> p;
    for (std::uint32_t a = 0; a < 3; ++a) p[a] = (from >> a) & 1 ? hi[a] : lo[a];
    const double start = p[axis], end = (to >> axis) & 1 ? hi[axis] : lo[axis];
    std::vector<std::uint32_t> pts;
    pts.reserve(k + 1);
    pts.push_back(corner[from]);
    for (std::uint32_t s = 1; s < k; ++s) {
      p[axis] = start + (end - start) * s / k;
      pts.push_back(b.point(p[0], p[1], p[2], -1));
    }
    pts.push_back(corner[to]);
    const std::uint32_t id = b.curve(std::move(pts));
    edge_curve[from][to] = static_cast<int>(id);
    return fwd(id);
  };
  for (std::size_t f = 0; f < faces.size(); ++f) {
    const Face& face = faces[f];
    const std::uint32_t c0 = face.o, c1 = c0 | 1u << face.u, c2 = c1 | 1u << face.v,
                        c3 = c0 | 1u << face.v;
    b.add_loop(f, {edge(c0, c1), edge(c1, c2), edge(c2, c3), edge(c3, c0)});
    for (std::uint32_t j = 1; j < edge_pieces[face.v]; ++j)
      for (std::uint32_t i = 1; i < edge_pieces[face.u]; ++i) {
        const std::array<double, 3> p = grid(face, i, j);
        if (keep(f, p)) b.point(p[0], p[1], p[2], static_cast<int>(f));
      }
  }
  // The hole of the top face is the cylinder's bottom circle, clockwise from above.
  b.add_loop(0, {rev(c.bottom[2]), rev(c.bottom[1]), rev(c.bottom[0])});
  return b.finish();
}

Model generate_sphere_cap(double rho) {
  const char* what = "sphere-cap";
  check_rho(rho, 0.5, "0.5", what);
  check_estimate(kPi / (rho * rho), what);
  const std::vector<std::uint32_t> sizes = sphere_cap_rings(rho);
  const std::size_t n_points = 1 + sum(sizes);
  check_size(static_cast<double>(n_points), what);

  const std::uint32_t n_rows = static_cast<std::uint32_t>(sizes.size());
  const double dalpha = kCapAngle / n_rows;
  Builder b(what, n_points, 2 * kSectors, kSectors);
  const std::uint32_t pole = b.point(0, 0, 1, -1);
  // Ring j (0-based) is row j + 1; in each, the points at multiples of n/kSectors
  // lie on the meridian seams, and the last ring is the free rim.
  Rings rings;
  rings.n = sizes;
  rings.start.reserve(n_rows);
  for (std::uint32_t j = 0; j < n_rows; ++j) {
    const double alpha = j + 1 == n_rows ? kCapAngle : (j + 1) * dalpha;
    const std::uint32_t m = sizes[j] / kSectors;
    const bool rim = j + 1 == n_rows;
    rings.start.push_back(add_ring(
        b, sizes[j], 0.0, std::sin(alpha), std::cos(alpha),
        [&](std::uint32_t k) { return rim || k % m == 0 ? -1 : static_cast<int>(k / m); }));
  }
  // Curves 0..2: meridians from the pole to the rim; curves 3..5: rim arcs.
  for (std::uint32_t s = 0; s < kSectors; ++s) {
    std::vector<std::uint32_t> pts;
    pts.reserve(n_rows + 1);
    pts.push_back(pole);
    for (std::uint32_t j = 0; j < n_rows; ++j)
      pts.push_back(rings.at(j, s * (sizes[j] / kSectors)));
    b.curve(std::move(pts));
  }
  const std::uint32_t m_rim = sizes.back() / kSectors;
  for (std::uint32_t s = 0; s < kSectors; ++s)
    b.curve(rings.arc(n_rows - 1, s * m_rim, (s + 1) * m_rim));
  // Seen from outside (above), out along meridian s, along the rim with the angle,
  // back along meridian s + 1: counter-clockwise (paper section 6, Fig. 13).
  for (std::uint32_t s = 0; s < kSectors; ++s)
    b.add_loop(s, {fwd(s), fwd(kSectors + s), rev((s + 1) % kSectors)});
  return b.finish();
}

double sphere_cap_rho_for_triangles(double n_triangles) {
  constexpr double kRhoMax = 0.5, kTrianglesMax = 4e7;
  const double fewest = sphere_cap_triangles(sphere_cap_rings(kRhoMax));
  if (!std::isfinite(n_triangles) || n_triangles < fewest || n_triangles > kTrianglesMax)
    throw InputError("", 0,
                     "sphere-cap: the number of triangles must be between " +
                         std::to_string(static_cast<long>(fewest)) + " and 4e7");
  // Bisection on log(rho); the count falls with rho, up to small steps where a
  // ring's size is rounded, so keep the best rho seen. lo = 2e-4 gives about
  // 1.6e8 triangles, above every target.
  double lo = 2e-4, hi = kRhoMax;
  double best = kRhoMax, best_error = std::abs(fewest - n_triangles);
  for (int it = 0; it < 60; ++it) {
    const double mid = std::sqrt(lo * hi);
    const double t = sphere_cap_triangles(sphere_cap_rings(mid));
    if (std::abs(t - n_triangles) < best_error) {
      best_error = std::abs(t - n_triangles);
      best = mid;
    }
    if (t >= n_triangles)
      lo = mid;
    else
      hi = mid;
  }
  return best;
}

}  // namespace sdmesh
