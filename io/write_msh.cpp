// Gmsh .msh 4.1 (ASCII): one surface entity per patch, one curve entity per model
// curve, a physical group per patch tag; one volume entity per closed part of the
// result (MeshResult::parts), bounded by its patches' surfaces, so that Gmsh's 3D
// mesher fills the file as written; nodes numbered as the model's points.
#include "io/mesh_writers.h"

#include <algorithm>
#include <map>
#include <string>
#include <vector>

namespace sdmesh::detail {
namespace {

// A $Nodes or $Elements header: <blocks> <items> <min tag> <max tag>, the tags
// 1 .. items ("0 0" when there are none).
void put_counts(TextWriter& out, std::size_t blocks, std::size_t items) {
  out.put_integer(count(blocks));
  out.put(' ');
  out.put_integer(count(items));
  out.put(items == 0 ? " 0 0\n" : " 1 ");
  if (items != 0) {
    out.put_integer(count(items));
    out.put('\n');
  }
}

}  // namespace

void write_msh(TextWriter& out, const Model& model, const MeshResult& result, ProgressTicker& tick) {
  const std::size_t n = model.points.size();
  const std::size_t m = result.triangles.size();
  const std::size_t n_curves = model.curves.size();
  // One surface entity per patch (at least one, to hold the nodes), one curve
  // entity per model curve.
  const std::size_t n_entities = std::max<std::size_t>(1, model.patches.size());

  // Physical groups: one per distinct patch tag; its number is the tag itself when
  // every tag is positive, else 1, 2, ... in increasing tag order.
  const std::map<int, int> physical = msh_physical_groups(model);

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
  // The closed parts, each a volume entity (tag k + 1, physical group k + 1 of
  // dimension 3, "volume_<k+1>") bounded by its patches' surfaces.
  std::vector<const OrientedPart*> shells;
  for (const OrientedPart& part : result.parts)
    if (part.closed && !part.patches.empty()) shells.push_back(&part);
  std::vector<char> flipped(n_entities, 0);
  for (auto p : result.flipped_patches)
    if (p < n_entities) flipped[p] = 1;

  // Every curve entity is in the 1D physical group 1, "curves" (readers such as
  // meshio want a physical tag on every element block).
  out.put("$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$PhysicalNames\n");
  out.put_integer(count(physical.size() + (n_curves > 0 ? 1 : 0) + shells.size()));
  out.put('\n');
  if (n_curves > 0) out.put("1 1 \"curves\"\n");
  for (const auto& [tag, number] : physical) {
    out.put("2 ");
    out.put_integer(number);
    out.put(" \"patch_");
    out.put_integer(tag);
    out.put("\"\n");
  }
  for (std::size_t k = 0; k < shells.size(); ++k) {
    out.put("3 ");
    out.put_integer(count(k + 1));
    out.put(" \"volume_");
    out.put_integer(count(k + 1));
    out.put("\"\n");
  }
  out.put("$EndPhysicalNames\n$Entities\n0 ");
  out.put_integer(count(n_curves));
  out.put(' ');
  out.put_integer(count(n_entities));
  out.put(' ');
  out.put_integer(count(shells.size()));
  out.put('\n');
  auto put_box = [&](const auto& for_each_point) { put_msh_box(out, model, for_each_point); };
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
      const std::vector<long long> bounding = msh_bounding_curves(model.patches[p], flipped[p] != 0);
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
  // Volumes: each surface signed + where its triangles face out of the volume (the
  // part's volume as written is positive), - where they face in.
  for (std::size_t k = 0; k < shells.size(); ++k) {
    const OrientedPart& part = *shells[k];
    out.put_integer(count(k + 1));
    put_box([&](auto&& add) {
      for (std::uint32_t p : part.patches)
        if (p < n_entities)
          for (std::size_t t : by_patch[p])
            for (std::uint32_t v : result.triangles[t]) add(v);
    });
    out.put(" 1 ");
    out.put_integer(count(k + 1));
    out.put(' ');
    out.put_integer(count(part.patches.size()));
    const long long sign = part.volume_after < 0 ? -1 : 1;
    for (std::uint32_t p : part.patches) {
      out.put(' ');
      out.put_integer(sign * (static_cast<long long>(p) + 1));
    }
    out.put('\n');
  }
  out.put("$EndEntities\n$Nodes\n");
  std::size_t node_blocks = 0;
  for (const auto& b : curve_nodes) node_blocks += b.empty() ? 0 : 1;
  for (const auto& b : surface_nodes) node_blocks += b.empty() ? 0 : 1;
  put_counts(out, node_blocks, n);
  std::size_t done = 0;
  auto put_node_block = [&](int dim, std::size_t entity, const std::vector<std::uint32_t>& block) {
    if (block.empty()) return;
    out.put_integer(dim);
    out.put(' ');
    out.put_integer(count(entity));
    out.put(" 0 ");
    out.put_integer(count(block.size()));
    out.put('\n');
    out.put_each(block.size(), [&](TextWriter& w, std::size_t i) {
      w.put_integer(static_cast<long long>(block[i]) + 1);
      w.put('\n');
    });
    const std::size_t before = done;
    out.put_each(
        block.size(), [&](TextWriter& w, std::size_t i) { put_point(w, model.points[block[i]]); },
        [&](std::size_t k) { tick.at(done = before + k); });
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
  put_counts(out, element_blocks, n_elements);
  long long element = 1;
  for (std::size_t p = 0; p < n_entities; ++p) {
    if (by_patch[p].empty()) continue;
    out.put("2 ");
    out.put_integer(count(p + 1));
    out.put(" 2 ");
    out.put_integer(count(by_patch[p].size()));
    out.put('\n');
    const auto& block = by_patch[p];
    const long long first = element;
    const std::size_t before = done;
    out.put_each(
        block.size(),
        [&](TextWriter& w, std::size_t i) {
          w.put_integer(first + static_cast<long long>(i));
          w.put(' ');
          put_triangle(w, result.triangles[block[i]], 1);
        },
        [&](std::size_t k) { tick.at(done = before + k); });
    element += static_cast<long long>(block.size());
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

}  // namespace sdmesh::detail
