// One part of a partitioned MSH 4.1 mesh (distributed/write_msh_part.h); the whole
// file's layout is write_mesh()'s (io/, docs "Formats": MSH out).
#include "distributed/write_msh_part.h"

#include <algorithm>
#include <limits>
#include <map>

#include "io/msh_layout.h"
#include "io/write_file_atomic.h"

namespace sdmesh::distributed {
namespace {

using detail::TextWriter;

void put_numbers(TextWriter& out, std::initializer_list<long long> values) {
  bool first = true;
  for (const long long v : values) {
    if (!first) out.put(' ');
    out.put_integer(v);
    first = false;
  }
  out.put('\n');
}

/// The box of the points, as the whole file writes it.
void put_box(TextWriter& out, const Model& model, const std::vector<std::uint32_t>& points) {
  detail::put_msh_box(out, model, [&](auto&& add) {
    for (const std::uint32_t v : points) add(v);
  });
}

}  // namespace

void write_msh_part(const std::string& path, const Model& model, const MshPart& part) {
  const std::size_t n_points = model.points.size(), n_curves = model.curves.size();
  // The points this part holds: its patches' (loops and interiors) and those of
  // the curves whose segments it writes.
  std::vector<char> held(n_points, 0), bounds(n_curves, 0), mine(model.patches.size(), 0);
  for (const std::uint32_t p : part.patches) {
    mine[p] = 1;
    for (const Loop& loop : model.patches[p].loops)
      for (const CurveRef& r : loop.curves) bounds[r.curve] = 1;
  }
  for (std::size_t c = 0; c < n_curves; ++c)
    if (bounds[c] || part.writes_curve[c])
      for (const std::uint32_t v : model.curves[c].points) held[v] = 1;
  for (std::size_t v = 0; v < n_points; ++v)
    if (model.owner[v] >= 0 && mine[static_cast<std::size_t>(model.owner[v])]) held[v] = 1;

  // Classified as the whole file does: a curve point on the first curve through it,
  // an interior point on its patch's surface.
  std::vector<std::vector<std::uint32_t>> on_curve(n_curves), on_surface(model.patches.size());
  std::vector<char> placed(n_points, 0);
  for (std::size_t c = 0; c < n_curves; ++c)
    for (const std::uint32_t v : model.curves[c].points)
      if (!placed[v]) {
        placed[v] = 1;
        if (held[v]) on_curve[c].push_back(v);
      }
  for (std::uint32_t v = 0; v < n_points; ++v)
    if (!placed[v] && held[v]) on_surface[static_cast<std::size_t>(model.owner[v])].push_back(v);
  std::vector<char> curve_entity(n_curves, 0);
  for (std::size_t c = 0; c < n_curves; ++c)
    curve_entity[c] = bounds[c] || part.writes_curve[c] || !on_curve[c].empty();

  const std::map<int, int> physical = detail::msh_physical_groups(model);

  detail::AtomicFile file(path);
  TextWriter out(file);
  out.put("$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$PhysicalNames\n");
  out.put_integer(static_cast<long long>(physical.size() + (n_curves > 0 ? 1 : 0)));
  out.put(n_curves > 0 ? "\n1 1 \"curves\"\n" : "\n");
  for (const auto& [tag, group] : physical) {
    out.put("2 ");
    out.put_integer(group);
    out.put(" \"patch_");
    out.put_integer(tag);
    out.put("\"\n");
  }
  out.put("$EndPhysicalNames\n$Entities\n");
  put_numbers(out, {0, static_cast<long long>(std::count(curve_entity.begin(), curve_entity.end(), 1)),
                    static_cast<long long>(part.patches.size()), 0});
  for (std::size_t c = 0; c < n_curves; ++c) {
    if (!curve_entity[c]) continue;
    out.put_integer(static_cast<long long>(c + 1));
    put_box(out, model, model.curves[c].points);
    out.put(" 1 1 0\n");
  }
  for (std::size_t k = 0; k < part.patches.size(); ++k) {
    const std::uint32_t p = part.patches[k];
    std::vector<std::uint32_t> corners;
    for (const auto& t : part.triangles[k]) corners.insert(corners.end(), t.begin(), t.end());
    corners.insert(corners.end(), on_surface[p].begin(), on_surface[p].end());
    out.put_integer(static_cast<long long>(p + 1));
    put_box(out, model, corners);
    out.put(" 1 ");
    out.put_integer(physical.at(model.patches[p].tag));
    const std::vector<long long> bounding = detail::msh_bounding_curves(model.patches[p], part.flipped[p] != 0);
    out.put(' ');
    out.put_integer(static_cast<long long>(bounding.size()));
    for (const long long b : bounding) {
      out.put(' ');
      out.put_integer(b);
    }
    out.put('\n');
  }

  // Nodes: one block per entity that holds some.
  std::size_t n_blocks = 0, n_nodes = 0;
  long long lowest = std::numeric_limits<long long>::max(), highest = 0;
  for (std::uint32_t v = 0; v < n_points; ++v)
    if (held[v]) ++n_nodes, lowest = std::min<long long>(lowest, v + 1), highest = v + 1;
  for (const auto& b : on_curve) n_blocks += !b.empty();
  for (const auto& b : on_surface) n_blocks += !b.empty();
  out.put("$EndEntities\n$Nodes\n");
  put_numbers(out, {static_cast<long long>(n_blocks), static_cast<long long>(n_nodes), n_nodes ? lowest : 0,
                    highest});
  const auto put_nodes = [&](long long dim, std::size_t entity, const std::vector<std::uint32_t>& nodes) {
    if (nodes.empty()) return;
    put_numbers(out, {dim, static_cast<long long>(entity + 1), 0, static_cast<long long>(nodes.size())});
    for (const std::uint32_t v : nodes) put_numbers(out, {static_cast<long long>(v) + 1});
    for (const std::uint32_t v : nodes) {
      detail::put_xyz(out, model.points[v]);
      out.put('\n');
    }
  };
  for (std::size_t c = 0; c < n_curves; ++c) put_nodes(1, c, on_curve[c]);
  for (const std::uint32_t p : part.patches) put_nodes(2, p, on_surface[p]);

  // Elements: this part's triangles with the whole mesh's tags (1..M in patch
  // order), then the segments of the curves it writes (tags after M, curve order).
  std::size_t n_elements = 0, n_element_blocks = 0;
  for (const auto& t : part.triangles) n_elements += t.size(), n_element_blocks += !t.empty();
  std::vector<std::uint64_t> first_segment(n_curves + 1, 0);
  for (std::size_t c = 0; c < n_curves; ++c) {
    const std::size_t n = model.curves[c].points.size();
    first_segment[c + 1] = first_segment[c] + (n >= 2 ? n - 1 : 0);
    if (part.writes_curve[c] && n >= 2) n_elements += n - 1, ++n_element_blocks;
  }
  out.put("$EndNodes\n$Elements\n");
  long long lowest_element = 0, highest_element = 0;
  for (std::size_t k = 0; k < part.patches.size() && !lowest_element; ++k)
    if (!part.triangles[k].empty()) lowest_element = static_cast<long long>(part.first_triangle[part.patches[k]]) + 1;
  for (std::size_t k = part.patches.size(); k-- > 0 && !highest_element;)
    if (!part.triangles[k].empty())
      highest_element = static_cast<long long>(part.first_triangle[part.patches[k]] + part.triangles[k].size());
  for (std::size_t c = 0; c < n_curves; ++c)
    if (part.writes_curve[c] && first_segment[c + 1] > first_segment[c]) {
      const auto first = static_cast<long long>(part.n_triangles + first_segment[c]) + 1;
      if (!lowest_element) lowest_element = first;
      highest_element = static_cast<long long>(part.n_triangles + first_segment[c + 1]);
    }
  put_numbers(out, {static_cast<long long>(n_element_blocks), static_cast<long long>(n_elements), lowest_element,
                    highest_element});
  for (std::size_t k = 0; k < part.patches.size(); ++k) {
    if (part.triangles[k].empty()) continue;
    put_numbers(out, {2, static_cast<long long>(part.patches[k]) + 1, 2,
                      static_cast<long long>(part.triangles[k].size())});
    auto tag = static_cast<long long>(part.first_triangle[part.patches[k]]);
    for (const auto& t : part.triangles[k]) put_numbers(out, {++tag, t[0] + 1LL, t[1] + 1LL, t[2] + 1LL});
  }
  for (std::size_t c = 0; c < n_curves; ++c) {
    const auto& points = model.curves[c].points;
    if (!part.writes_curve[c] || points.size() < 2) continue;
    put_numbers(out, {1, static_cast<long long>(c) + 1, 1, static_cast<long long>(points.size() - 1)});
    auto tag = static_cast<long long>(part.n_triangles + first_segment[c]);
    for (std::size_t i = 0; i + 1 < points.size(); ++i) put_numbers(out, {++tag, points[i] + 1LL, points[i + 1] + 1LL});
  }
  out.put("$EndElements\n");
  out.flush();
  file.commit();
}

}  // namespace sdmesh::distributed
