// A picture of a mesh as SVG: orthographic view from a fixed direction, painter's
// algorithm, back faces culled, flat Lambert shading (include/sdmesh/io.h).
#include <sdmesh/error.h>
#include <sdmesh/io.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "io/write_file_atomic.h"

namespace sdmesh {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kSize = 800;   // the viewBox is kSize x kSize
constexpr double kMargin = 20;  // free border inside the viewBox
constexpr double kAzimuthDeg = 30, kElevationDeg = 25;
constexpr std::array<double, 3> kBaseColor = {150, 170, 200};  // grey-blue, fully lit
constexpr double kAmbient = 0.3;  // brightness of a face turned away from the light

using Vec = std::array<double, 3>;

Vec sub(const Point3& a, const Point3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
double dot(const Vec& a, const Vec& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
double dot(const Point3& a, const Vec& b) { return a.x * b[0] + a.y * b[1] + a.z * b[2]; }
Vec cross(const Vec& a, const Vec& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
Vec normalized(const Vec& v) {
  const double len = std::sqrt(dot(v, v));
  return len > 0 ? Vec{v[0] / len, v[1] / len, v[2] / len} : Vec{0, 0, 0};
}

/// The camera: `toward` points from the scene to the viewer; right and up span
/// the screen, and right x up = toward.
struct View {
  Vec toward, right, up;
};

View fixed_view() {
  const double az = kAzimuthDeg * kPi / 180, el = kElevationDeg * kPi / 180;
  View v;
  v.toward = {std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el)};
  v.right = {-std::sin(az), std::cos(az), 0};
  v.up = {-std::sin(el) * std::cos(az), -std::sin(el) * std::sin(az), std::cos(el)};
  return v;
}

/// Appends v rounded to two decimals, without locale or iostreams.
void put_fixed2(detail::TextWriter& out, double v) {
  long long q = std::llround(v * 100);
  if (q < 0) {
    out.put('-');
    q = -q;
  }
  out.put_integer(q / 100);
  out.put('.');
  out.put(static_cast<char>('0' + q / 10 % 10));
  out.put(static_cast<char>('0' + q % 10));
}

void put_hex_byte(detail::TextWriter& out, int v) {
  const char* digits = "0123456789abcdef";
  out.put(digits[(v >> 4) & 15]);
  out.put(digits[v & 15]);
}

}  // namespace

void write_svg(const std::string& path, const Model& model, const MeshResult& result) {
  const std::vector<Point3>& pts = model.points;
  const std::size_t n_points = pts.size();
  for (std::size_t t = 0; t < result.triangles.size(); ++t) {
    for (std::uint32_t v : result.triangles[t]) {
      if (v >= n_points) {
        throw InputError(path, 0,
                         "triangle " + std::to_string(t) + " refers to point " + std::to_string(v) +
                             ", but the model has " + std::to_string(n_points) + " points");
      }
      const Point3& p = pts[v];
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
        throw InputError(path, 0,
                         "point " + std::to_string(v) + " has a coordinate that is not finite");
      }
    }
  }

  const View view = fixed_view();
  // Fit the projection of every triangle (front or back) into the viewBox, so the
  // framing does not depend on which faces are culled.
  double min_r = HUGE_VAL, max_r = -HUGE_VAL, min_u = HUGE_VAL, max_u = -HUGE_VAL;
  for (const auto& t : result.triangles)
    for (std::uint32_t v : t) {
      const double r = dot(pts[v], view.right), u = dot(pts[v], view.up);
      min_r = std::min(min_r, r);
      max_r = std::max(max_r, r);
      min_u = std::min(min_u, u);
      max_u = std::max(max_u, u);
    }
  const double extent = std::max(max_r - min_r, max_u - min_u);
  const double scale = extent > 0 && std::isfinite(extent) ? (kSize - 2 * kMargin) / extent : 1.0;
  const double mid_r = result.triangles.empty() ? 0 : 0.5 * (min_r + max_r);
  const double mid_u = result.triangles.empty() ? 0 : 0.5 * (min_u + max_u);
  const auto screen_x = [&](const Point3& p) {
    return 0.5 * kSize + scale * (dot(p, view.right) - mid_r);
  };
  const auto screen_y = [&](const Point3& p) {
    return 0.5 * kSize - scale * (dot(p, view.up) - mid_u);
  };

  // Front faces (normal towards the viewer), to be drawn far to near; ties by
  // triangle index, so the file does not depend on the sort's implementation.
  struct Face {
    double depth;
    std::uint32_t triangle;
  };
  std::vector<Face> faces;
  faces.reserve(result.triangles.size());
  double edge_sum = 0;
  for (std::size_t t = 0; t < result.triangles.size(); ++t) {
    const auto& tri = result.triangles[t];
    const Point3 &a = pts[tri[0]], &b = pts[tri[1]], &c = pts[tri[2]];
    if (dot(cross(sub(b, a), sub(c, a)), view.toward) <= 0) continue;
    faces.push_back({dot(a, view.toward) + dot(b, view.toward) + dot(c, view.toward),
                     static_cast<std::uint32_t>(t)});
    edge_sum += std::hypot(screen_x(b) - screen_x(a), screen_y(b) - screen_y(a)) +
                std::hypot(screen_x(c) - screen_x(b), screen_y(c) - screen_y(b)) +
                std::hypot(screen_x(a) - screen_x(c), screen_y(a) - screen_y(c));
  }
  std::sort(faces.begin(), faces.end(), [](const Face& f, const Face& g) {
    return f.depth < g.depth || (f.depth == g.depth && f.triangle < g.triangle);
  });
  // Edges about 6% of the mean edge length wide: visible on coarse meshes, not
  // blackening fine ones.
  const double mean_edge = faces.empty() ? 0 : edge_sum / (3.0 * static_cast<double>(faces.size()));
  const double stroke = std::clamp(0.06 * mean_edge, 0.05, 0.8);
  const Vec light = normalized({view.toward[0] + 0.6 * view.up[0] - 0.4 * view.right[0],
                                view.toward[1] + 0.6 * view.up[1] - 0.4 * view.right[1],
                                view.toward[2] + 0.6 * view.up[2] - 0.4 * view.right[2]});

  detail::AtomicFile file(path);
  detail::TextWriter out(file);
  out.put(
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 800 800\" width=\"800\" "
      "height=\"800\">\n"
      "<rect width=\"800\" height=\"800\" fill=\"#ffffff\"/>\n"
      "<g stroke=\"#1c2330\" stroke-linejoin=\"round\" stroke-width=\"");
  put_fixed2(out, stroke);
  out.put("\">\n");
  for (const Face& f : faces) {
    const auto& tri = result.triangles[f.triangle];
    const Point3 &a = pts[tri[0]], &b = pts[tri[1]], &c = pts[tri[2]];
    const double lambert = std::max(0.0, dot(normalized(cross(sub(b, a), sub(c, a))), light));
    const double shade = kAmbient + (1 - kAmbient) * lambert;
    out.put("<polygon points=\"");
    for (int k = 0; k < 3; ++k) {
      if (k > 0) out.put(' ');
      put_fixed2(out, screen_x(pts[tri[k]]));
      out.put(',');
      put_fixed2(out, screen_y(pts[tri[k]]));
    }
    out.put("\" fill=\"#");
    for (const double base : kBaseColor)
      put_hex_byte(out, static_cast<int>(std::clamp(std::lround(base * shade), 0L, 255L)));
    out.put("\"/>\n");
  }
  out.put("</g>\n</svg>\n");
  out.flush();
  file.commit();
}

}  // namespace sdmesh
