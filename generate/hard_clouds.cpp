// Hard but valid clouds (generate/hard_clouds.h): grids on parametric surfaces,
// loops on their rims, and the paper's surfaces moved off their surface.
#include "generate/hard_clouds.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <sdmesh/error.h>
#include <sdmesh/generate.h>

#include "generate/splitmix.h"

namespace sdmesh::detail {
namespace {

constexpr double kPi = 3.14159265358979323846;

struct P3 {
  double x, y, z;
};

std::uint32_t add_point(Model& m, P3 p, int owner) {
  m.points.push_back({p.x, p.y, p.z});
  m.owner.push_back(owner);
  return static_cast<std::uint32_t>(m.points.size() - 1);
}

// Closes the loop of points `loop` into curve c and adds it to patch p (forward).
void add_loop(Model& m, std::size_t patch, std::vector<std::uint32_t> loop) {
  loop.push_back(loop.front());
  m.curves.push_back(Curve{std::move(loop)});
  m.patches[patch].loops.push_back(Loop{{CurveRef{static_cast<std::uint32_t>(m.curves.size() - 1), false}}});
}

// One patch: the points f(u, v) of the grid us x vs, the rim a loop running
// counter-clockwise in (u, v) (so the patch lies left of it seen from f_u x f_v),
// interior points jittered by up to jitter times their smaller neighbouring
// spacing in each direction. keep(u, v) may drop interior points.
template <class F, class Keep>
Model grid_model(const std::vector<double>& us, const std::vector<double>& vs, F&& f, double jitter,
                 SplitMix64& rng, Keep&& keep) {
  Model m;
  m.patches.push_back(Patch{1, {}, {}});
  const std::size_t nu = us.size() - 1, nv = vs.size() - 1;
  std::vector<std::uint32_t> rim;
  auto at = [&](std::size_t i, std::size_t j) { rim.push_back(add_point(m, f(us[i], vs[j]), -1)); };
  for (std::size_t i = 0; i < nu; ++i) at(i, 0);
  for (std::size_t j = 0; j < nv; ++j) at(nu, j);
  for (std::size_t i = nu; i > 0; --i) at(i, nv);
  for (std::size_t j = nv; j > 0; --j) at(0, j);
  add_loop(m, 0, rim);
  for (std::size_t i = 1; i < nu; ++i) {
    for (std::size_t j = 1; j < nv; ++j) {
      const double du = std::min(us[i + 1] - us[i], us[i] - us[i - 1]);
      const double dv = std::min(vs[j + 1] - vs[j], vs[j] - vs[j - 1]);
      const double u = us[i] + jitter * du * rng.symmetric(), v = vs[j] + jitter * dv * rng.symmetric();
      if (keep(u, v)) add_point(m, f(u, v), 0);
    }
  }
  return m;
}

template <class F>
Model grid_model(const std::vector<double>& us, const std::vector<double>& vs, F&& f, double jitter,
                 SplitMix64& rng) {
  return grid_model(us, vs, f, jitter, rng, [](double, double) { return true; });
}

std::vector<double> even(int n, double h, double from = 0) {
  std::vector<double> out(static_cast<std::size_t>(n) + 1);
  for (int i = 0; i <= n; ++i) out[static_cast<std::size_t>(i)] = from + h * i;
  return out;
}

void check_jitter(double jitter) {
  if (!(jitter >= 0 && jitter < 0.5)) throw InputError("", 0, "jitter must be in [0, 0.5)");
}

}  // namespace

Model noisy_paper_surface(const std::string& shape, double rho, double amplitude, double tangential,
                          std::uint64_t seed) {
  Model m = shape == "torus"             ? generate_torus(rho)
            : shape == "sphere-cap"      ? generate_sphere_cap(rho)
            : shape == "cylinder-sphere" ? generate_cylinder_sphere(rho)
            : shape == "cylinder-cuboid" ? generate_cylinder_cuboid(rho)
                                         : throw InputError("", 0, "unknown shape '" + shape + "'");
  SplitMix64 rng(seed);
  for (std::size_t i = 0; i < m.points.size(); ++i) {
    Point3& p = m.points[i];
    // The unit normal of the generator's surface at p.
    double nx, ny, nz;
    if (shape == "torus") {
      const double r = std::hypot(p.x, p.y);
      nx = p.x - 2 * p.x / r, ny = p.y - 2 * p.y / r, nz = p.z;
    } else if (shape == "sphere-cap") {
      nx = p.x, ny = p.y, nz = p.z;
    } else if (shape == "cylinder-cuboid") {
      // The lid, the cylinder of radius 0.5 on the top face, then the box's faces
      // (a point on an edge moves along one of its faces' normals).
      const double r = std::hypot(p.x, p.y);
      nx = 0, ny = 0, nz = 1;
      if (p.z == 1) {
      } else if (std::abs(r - 0.5) < 1e-9 && p.z >= 0) {
        nx = p.x, ny = p.y, nz = 0;
      } else if (std::abs(p.x) == 1.25) {
        nx = p.x, nz = 0;
      } else if (std::abs(p.y) == 1) {
        ny = p.y, nz = 0;
      } else if (p.z == -1) {
        nz = -1;
      }
    } else if (p.z <= 2) {  // the cylinder of radius 1
      nx = p.x, ny = p.y, nz = 0;
    } else {  // the cap: radius 1.25 about (0, 0, 1.25)
      nx = p.x, ny = p.y, nz = p.z - 1.25;
    }
    const double len = std::sqrt(nx * nx + ny * ny + nz * nz);
    nx /= len, ny /= len, nz /= len;
    const double a = 0.5 * amplitude * rho * rng.symmetric();
    double tx = 0, ty = 0, tz = 0;
    if (tangential > 0 && m.owner[i] >= 0) {
      tx = rng.symmetric(), ty = rng.symmetric(), tz = rng.symmetric();
      const double d = tx * nx + ty * ny + tz * nz;
      tx = (tx - d * nx) * tangential * rho, ty = (ty - d * ny) * tangential * rho, tz = (tz - d * nz) * tangential * rho;
    }
    p = {p.x + a * nx + tx, p.y + a * ny + ty, p.z + a * nz + tz};
  }
  return m;
}

Model lifted_polygon(int n, double z, double tilt, bool irregular, std::uint64_t seed) {
  if (n < 3) throw InputError("", 0, "a polygon needs 3 points");
  SplitMix64 rng(seed);
  Model m;
  m.patches.push_back(Patch{1, {}, {}});
  std::vector<std::uint32_t> loop;
  for (int k = 0; k < n; ++k) {
    const double t = 2 * kPi * (k + (irregular ? 0.8 * (rng.uniform() - 0.5) : 0.0)) / n;
    const double x = std::cos(t), y = std::sin(t);
    loop.push_back(add_point(m, {x, y * std::cos(tilt) - z * std::sin(tilt), y * std::sin(tilt) + z * std::cos(tilt)}, -1));
  }
  add_loop(m, 0, loop);
  return m;
}

Model height_field(int n, double wavelength, double jitter, std::uint64_t seed) {
  check_jitter(jitter);
  SplitMix64 rng(seed);
  const double k = 2 * kPi / wavelength;
  return grid_model(even(n, 1), even(n, 1),
                    [&](double u, double v) { return P3{u, v, std::sin(k * u) * std::sin(k * v)}; }, jitter, rng);
}

Model saddle(double k, int n, double h, double jitter, std::uint64_t seed) {
  check_jitter(jitter);
  SplitMix64 rng(seed);
  const double from = -0.5 * n * h;
  return grid_model(even(n, h, from), even(n, h, from),
                    [&](double u, double v) { return P3{u, v, k * (u * u - v * v)}; }, jitter, rng);
}

Model anisotropic_sheet(double ratio, double jitter, std::uint64_t seed) {
  check_jitter(jitter);
  SplitMix64 rng(seed);
  const double hx = 1 / ratio;
  return grid_model(even(200, hx), even(10, 1),
                    [&](double u, double v) {
                      return P3{u, v, 0.3 * std::sin(3 * u / (200 * hx)) + 0.02 * v * v};
                    },
                    jitter, rng);
}

Model graded_sheet(double ratio, std::uint64_t seed) {
  SplitMix64 rng(seed);
  // Spacings 1, q, q^2, ... q^(m-1) = ratio.
  const int steps = 40;
  const double q = std::pow(ratio, 1.0 / (steps - 1));
  std::vector<double> us{0};
  for (int i = 0; i < steps; ++i) us.push_back(us.back() + std::pow(q, i));
  const double length = us.back();
  return grid_model(us, even(10, 1),
                    [&](double u, double v) { return P3{u, v, 0.1 * length * std::sin(kPi * u / length)}; },
                    0.2, rng);
}

Model curved_strip(int width, double radius, double jitter, std::uint64_t seed) {
  check_jitter(jitter);
  SplitMix64 rng(seed);
  const double h = 0.1;
  const int n = static_cast<int>(3 * radius / h);
  return grid_model(even(n, h), even(width, h),
                    [&](double u, double v) {
                      return P3{(radius + v) * std::cos(u / radius), (radius + v) * std::sin(u / radius),
                                0.5 * std::sin(u)};
                    },
                    jitter, rng);
}

Model slot_on_cylinder(double radius, std::uint64_t seed) {
  SplitMix64 rng(seed);
  auto f = [&](double s, double z) { return P3{radius * std::cos(s / radius), radius * std::sin(s / radius), z}; };
  // The slot: s in [6, 18], z in [5, 7]; interior points keep half a spacing off it.
  const double s0 = 6, s1 = 18, z0 = 5, z1 = 7;
  auto keep = [&](double s, double z) { return !(s > s0 - 0.5 && s < s1 + 0.5 && z > z0 - 0.5 && z < z1 + 0.5); };
  Model m = grid_model(even(24, 1), even(12, 1), f, 0.25, rng, keep);
  // The hole runs clockwise in (s, z): along the long side at z1 from s0 to s1 in 4
  // segments, one segment down to z0, back along z0 in 4, one segment up.
  std::vector<std::uint32_t> hole;
  for (int k = 0; k <= 4; ++k) hole.push_back(add_point(m, f(s0 + 3.0 * k, z1), -1));
  for (int k = 0; k <= 4; ++k) hole.push_back(add_point(m, f(s1 - 3.0 * k, z0), -1));
  add_loop(m, 0, hole);
  return m;
}

Model folded_sheet(double gap, double jitter, std::uint64_t seed) {
  check_jitter(jitter);
  SplitMix64 rng(seed);
  const double r = 0.5 * gap, lower = 15, upper = 9, arc = kPi * r, total = lower + arc + upper;
  const int n = static_cast<int>(total);
  auto f = [&](double s, double v) {
    if (s < lower) return P3{s, v, 0};
    if (s < lower + arc) {
      const double t = (s - lower) / r;
      return P3{lower + r * std::sin(t), v, r - r * std::cos(t)};
    }
    return P3{lower - (s - lower - arc), v, 2 * r};
  };
  return grid_model(even(n, total / n), even(8, 1), f, jitter, rng);
}

}  // namespace sdmesh::detail
