// Writers for triangle meshes: Wavefront .obj, .off, ASCII .ply, ASCII .stl,
// Gmsh .msh 4.1 (ASCII) and legacy .vtk (ASCII); vertex i = input point i (not STL).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <sdmesh/error.h>
#include <sdmesh/io.h>

#include "io/write_file_atomic.h"

namespace sdmesh {

namespace {

using Triangle = std::array<std::uint32_t, 3>;

const char* const kSupported = "expected .obj, .off, .ply, .stl, .msh or .vtk";

void put_xyz(detail::TextWriter& out, const Point3& p) {
  out.put_double(p.x);
  out.put(' ');
  out.put_double(p.y);
  out.put(' ');
  out.put_double(p.z);
}

void put_point(detail::TextWriter& out, const Point3& p) {
  put_xyz(out, p);
  out.put('\n');
}

void put_indices(detail::TextWriter& out, const Triangle& t, long long first) {
  out.put_integer(t[0] + first);
  out.put(' ');
  out.put_integer(t[1] + first);
  out.put(' ');
  out.put_integer(t[2] + first);
}

void put_triangle(detail::TextWriter& out, const Triangle& t, long long first) {
  put_indices(out, t, first);
  out.put('\n');
}

long long count(std::size_t n) { return static_cast<long long>(n); }

void write_obj(detail::TextWriter& out, const Model& model, const MeshResult& result) {
  for (const Point3& p : model.points) {
    out.put("v ");
    put_point(out, p);
  }
  for (const auto& t : result.triangles) {
    out.put("f ");
    put_triangle(out, t, 1);
  }
}

void write_off(detail::TextWriter& out, const Model& model, const MeshResult& result) {
  out.put("OFF\n");
  out.put_integer(count(model.points.size()));
  out.put(' ');
  out.put_integer(count(result.triangles.size()));
  out.put(" 0\n");
  for (const Point3& p : model.points) put_point(out, p);
  for (const auto& t : result.triangles) {
    out.put("3 ");
    put_triangle(out, t, 0);
  }
}

int tag_of(const Model& model, const MeshResult& result, std::size_t t) {
  return model.patches[result.triangle_patch[t]].tag;
}

void write_ply(detail::TextWriter& out, const Model& model, const MeshResult& result) {
  out.put("ply\nformat ascii 1.0\ncomment sdmesh\nelement vertex ");
  out.put_integer(count(model.points.size()));
  out.put("\nproperty double x\nproperty double y\nproperty double z\nelement face ");
  out.put_integer(count(result.triangles.size()));
  out.put("\nproperty list uchar int vertex_indices\nproperty int patch\nend_header\n");
  for (const Point3& p : model.points) put_point(out, p);
  for (std::size_t t = 0; t < result.triangles.size(); ++t) {
    out.put("3 ");
    put_indices(out, result.triangles[t], 0);
    out.put(' ');
    out.put_integer(tag_of(model, result, t));
    out.put('\n');
  }
}

// The unit normal of triangle abc (right-handed), or 0 0 0 when it has no direction.
Point3 unit_normal(const Point3& a, const Point3& b, const Point3& c) {
  // Scale the edges to at most 1 first, so that neither the cross product nor
  // its length overflows or underflows for extreme coordinates.
  double u[3] = {b.x - a.x, b.y - a.y, b.z - a.z};
  double v[3] = {c.x - a.x, c.y - a.y, c.z - a.z};
  for (double* e : {u, v}) {
    const double m = std::max({std::fabs(e[0]), std::fabs(e[1]), std::fabs(e[2])});
    if (!(m > 0) || !std::isfinite(m)) return {};
    for (int k = 0; k < 3; ++k) e[k] /= m;
  }
  double n[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
  const double m = std::max({std::fabs(n[0]), std::fabs(n[1]), std::fabs(n[2])});
  if (!(m > 0) || !std::isfinite(m)) return {};
  for (double& x : n) x /= m;
  const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  return {n[0] / len, n[1] / len, n[2] / len};
}

void write_stl(detail::TextWriter& out, const Model& model, const MeshResult& result) {
  out.put("solid sdmesh\n");
  for (const auto& t : result.triangles) {
    const Point3& a = model.points[t[0]];
    const Point3& b = model.points[t[1]];
    const Point3& c = model.points[t[2]];
    out.put("facet normal ");
    put_point(out, unit_normal(a, b, c));
    out.put("  outer loop\n");
    for (const Point3* p : {&a, &b, &c}) {
      out.put("    vertex ");
      put_point(out, *p);
    }
    out.put("  endloop\nendfacet\n");
  }
  out.put("endsolid sdmesh\n");
}

void write_vtk(detail::TextWriter& out, const Model& model, const MeshResult& result) {
  const std::size_t m = result.triangles.size();
  out.put("# vtk DataFile Version 3.0\nsdmesh\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS ");
  out.put_integer(count(model.points.size()));
  out.put(" double\n");
  for (const Point3& p : model.points) put_point(out, p);
  out.put("CELLS ");
  out.put_integer(count(m));
  out.put(' ');
  out.put_integer(4 * count(m));
  out.put('\n');
  for (const auto& t : result.triangles) {
    out.put("3 ");
    put_triangle(out, t, 0);
  }
  out.put("CELL_TYPES ");
  out.put_integer(count(m));
  out.put('\n');
  for (std::size_t t = 0; t < m; ++t) out.put("5\n");
  out.put("CELL_DATA ");
  out.put_integer(count(m));
  out.put("\nSCALARS patch_tag int 1\nLOOKUP_TABLE default\n");
  for (std::size_t t = 0; t < m; ++t) {
    out.put_integer(tag_of(model, result, t));
    out.put('\n');
  }
}

void write_msh(detail::TextWriter& out, const Model& model, const MeshResult& result) {
  const std::size_t n = model.points.size();
  const std::size_t m = result.triangles.size();
  const std::size_t n_curves = model.curves.size();
  // One surface entity per patch (at least one, to hold the nodes), one curve
  // entity per model curve.
  const std::size_t n_entities = std::max<std::size_t>(1, model.patches.size());

  // Physical groups: one per distinct patch tag; its number is the tag itself when
  // every tag is positive, else 1, 2, ... in increasing tag order.
  std::map<int, int> physical;
  for (const Patch& p : model.patches) physical.emplace(p.tag, 0);
  const bool tags_positive = physical.empty() || physical.begin()->first > 0;
  int next = 1;
  for (auto& [tag, number] : physical) number = tags_positive ? tag : next++;

  // Triangles grouped by patch (stable), element tags 1..M in that order.
  std::vector<std::vector<std::size_t>> by_patch(n_entities);
  for (std::size_t t = 0; t < m; ++t) by_patch[result.triangle_patch[t]].push_back(t);

  // Nodes are classified as the model says: a curve point on the first curve
  // through it (entity dim 1), an interior point on its patch's surface (dim 2);
  // a point on neither (not a valid model) on surface 1.
  std::vector<std::vector<std::uint32_t>> surface_nodes(n_entities), curve_nodes(n_curves);
  std::vector<char> placed(n, 0);
  for (std::size_t c = 0; c < n_curves; ++c) {
    for (std::uint32_t v : model.curves[c].points) {
      if (v < n && !placed[v]) {
        placed[v] = 1;
        curve_nodes[c].push_back(v);
      }
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (placed[i]) continue;
    const int o = i < model.owner.size() ? model.owner[i] : -1;
    surface_nodes[o >= 0 && static_cast<std::size_t>(o) < n_entities ? o : 0].push_back(
        static_cast<std::uint32_t>(i));
  }
  std::vector<char> flipped(n_entities, 0);
  for (auto p : result.flipped_patches)
    if (p < n_entities) flipped[p] = 1;

  // Every curve entity is in the 1D physical group 1, "curves" (readers such as
  // meshio want a physical tag on every element block).
  out.put("$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$PhysicalNames\n");
  out.put_integer(count(physical.size() + (n_curves > 0 ? 1 : 0)));
  out.put('\n');
  if (n_curves > 0) out.put("1 1 \"curves\"\n");
  for (const auto& [tag, number] : physical) {
    out.put("2 ");
    out.put_integer(number);
    out.put(" \"patch_");
    out.put_integer(tag);
    out.put("\"\n");
  }
  out.put("$EndPhysicalNames\n$Entities\n0 ");
  out.put_integer(count(n_curves));
  out.put(' ');
  out.put_integer(count(n_entities));
  out.put(" 0\n");
  auto put_box = [&](const auto& for_each_point) {
    double lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};
    bool any = false;
    for_each_point([&](std::uint32_t v) {
      const Point3& q = model.points[v];
      const double c[3] = {q.x, q.y, q.z};
      for (int k = 0; k < 3; ++k) {
        lo[k] = any ? std::min(lo[k], c[k]) : c[k];
        hi[k] = any ? std::max(hi[k], c[k]) : c[k];
      }
      any = true;
    });
    for (double c : {lo[0], lo[1], lo[2], hi[0], hi[1], hi[2]}) {
      out.put(' ');
      out.put_double(c);
    }
  };
  for (std::size_t c = 0; c < n_curves; ++c) {
    out.put_integer(count(c + 1));
    put_box([&](auto&& add) {
      for (std::uint32_t v : model.curves[c].points) add(v);
    });
    out.put(" 1 1 0\n");  // physical group 1 ("curves"), no bounding points
  }
  for (std::size_t p = 0; p < n_entities; ++p) {
    out.put_integer(count(p + 1));
    put_box([&](auto&& add) {
      for (std::size_t t : by_patch[p])
        for (std::uint32_t v : result.triangles[t]) add(v);
      for (std::uint32_t v : surface_nodes[p]) add(v);
    });
    if (p < model.patches.size()) {
      out.put(" 1 ");
      out.put_integer(physical.at(model.patches[p].tag));
      // Bounding curves, signed, loop after loop, running the way the patch's
      // triangles do (a flipped patch's loops backwards): reading the file back
      // gives the same, consistently oriented model.
      std::vector<long long> bounding;
      for (const Loop& loop : model.patches[p].loops) {
        const std::size_t first = bounding.size();
        for (const CurveRef& r : loop.curves) {
          const long long tag = static_cast<long long>(r.curve) + 1;
          bounding.push_back(r.reversed != (flipped[p] != 0) ? -tag : tag);
        }
        if (flipped[p]) std::reverse(bounding.begin() + static_cast<long>(first), bounding.end());
      }
      out.put(' ');
      out.put_integer(count(bounding.size()));
      for (long long b : bounding) {
        out.put(' ');
        out.put_integer(b);
      }
      out.put('\n');
    } else {
      out.put(" 0 0\n");
    }
  }
  out.put("$EndEntities\n$Nodes\n");
  std::size_t node_blocks = 0;
  for (const auto& b : curve_nodes) node_blocks += b.empty() ? 0 : 1;
  for (const auto& b : surface_nodes) node_blocks += b.empty() ? 0 : 1;
  out.put_integer(count(node_blocks));
  out.put(' ');
  out.put_integer(count(n));
  out.put(n == 0 ? " 0 0\n" : " 1 ");
  if (n != 0) {
    out.put_integer(count(n));
    out.put('\n');
  }
  auto put_node_block = [&](int dim, std::size_t entity, const std::vector<std::uint32_t>& block) {
    if (block.empty()) return;
    out.put_integer(dim);
    out.put(' ');
    out.put_integer(count(entity));
    out.put(" 0 ");
    out.put_integer(count(block.size()));
    out.put('\n');
    for (std::uint32_t v : block) {
      out.put_integer(static_cast<long long>(v) + 1);
      out.put('\n');
    }
    for (std::uint32_t v : block) put_point(out, model.points[v]);
  };
  for (std::size_t c = 0; c < n_curves; ++c) put_node_block(1, c + 1, curve_nodes[c]);
  for (std::size_t p = 0; p < n_entities; ++p) put_node_block(2, p + 1, surface_nodes[p]);
  out.put("$EndNodes\n$Elements\n");
  std::size_t n_lines = 0;
  std::size_t element_blocks = 0;
  for (const auto& b : by_patch) element_blocks += b.empty() ? 0 : 1;
  for (const Curve& c : model.curves) {
    if (c.points.size() >= 2) ++element_blocks;
    n_lines += c.points.size() >= 2 ? c.points.size() - 1 : 0;
  }
  const std::size_t n_elements = m + n_lines;
  out.put_integer(count(element_blocks));
  out.put(' ');
  out.put_integer(count(n_elements));
  out.put(n_elements == 0 ? " 0 0\n" : " 1 ");
  if (n_elements != 0) {
    out.put_integer(count(n_elements));
    out.put('\n');
  }
  long long element = 1;
  for (std::size_t p = 0; p < n_entities; ++p) {
    if (by_patch[p].empty()) continue;
    out.put("2 ");
    out.put_integer(count(p + 1));
    out.put(" 2 ");
    out.put_integer(count(by_patch[p].size()));
    out.put('\n');
    for (std::size_t t : by_patch[p]) {
      out.put_integer(element++);
      out.put(' ');
      put_triangle(out, result.triangles[t], 1);
    }
  }
  // Each curve's segments in order (line elements, type 1), tags after the triangles.
  for (std::size_t c = 0; c < n_curves; ++c) {
    const auto& pts = model.curves[c].points;
    if (pts.size() < 2) continue;
    out.put("1 ");
    out.put_integer(count(c + 1));
    out.put(" 1 ");
    out.put_integer(count(pts.size() - 1));
    out.put('\n');
    for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
      out.put_integer(element++);
      out.put(' ');
      out.put_integer(static_cast<long long>(pts[i]) + 1);
      out.put(' ');
      out.put_integer(static_cast<long long>(pts[i + 1]) + 1);
      out.put('\n');
    }
  }
  out.put("$EndElements\n");
}

}  // namespace

void write_mesh(const std::string& path, const Model& model, const MeshResult& result) {
  const std::string ext = detail::lowercase_extension(path);
  void (*writer)(detail::TextWriter&, const Model&, const MeshResult&) = nullptr;
  bool needs_patches = true;
  if (ext == ".obj") {
    writer = write_obj;
    needs_patches = false;
  } else if (ext == ".off") {
    writer = write_off;
    needs_patches = false;
  } else if (ext == ".stl") {
    writer = write_stl;
    needs_patches = false;
  } else if (ext == ".ply") {
    writer = write_ply;
  } else if (ext == ".msh") {
    writer = write_msh;
  } else if (ext == ".vtk") {
    writer = write_vtk;
  } else {
    throw InputError(path, 0, "unknown output format '" + ext + "' (" + kSupported + ")");
  }
  const std::size_t n_points = model.points.size();
  for (std::size_t t = 0; t < result.triangles.size(); ++t) {
    for (std::uint32_t v : result.triangles[t]) {
      if (v >= n_points) {
        throw InputError(path, 0, "triangle " + std::to_string(t) + " refers to point " +
                                      std::to_string(v) + ", but the model has " +
                                      std::to_string(n_points) + " points");
      }
    }
  }
  if (needs_patches) {
    if (result.triangle_patch.size() != result.triangles.size()) {
      throw InputError(path, 0, std::to_string(result.triangles.size()) + " triangles but " +
                                    std::to_string(result.triangle_patch.size()) +
                                    " triangle patches");
    }
    for (std::size_t t = 0; t < result.triangle_patch.size(); ++t) {
      if (result.triangle_patch[t] >= model.patches.size()) {
        throw InputError(path, 0, "triangle " + std::to_string(t) + " refers to patch " +
                                      std::to_string(result.triangle_patch[t]) +
                                      ", but the model has " +
                                      std::to_string(model.patches.size()) + " patches");
      }
    }
  }

  detail::AtomicFile file(path);
  detail::TextWriter out(file);
  writer(out, model, result);
  out.flush();
  file.commit();
}

}  // namespace sdmesh
