#pragma once
/// Pieces of the MSH 4.1 layout that write_mesh() (io/write_mesh.cpp) defines and
/// the partitioned writer (distributed/write_msh_part.cpp) repeats part by part,
/// and the coordinate triple every text writer puts: once, so the files agree.
#include <algorithm>
#include <map>
#include <vector>

#include <sdmesh/model.h>

#include "io/write_file_atomic.h"

namespace sdmesh::detail {

/// "x y z" in shortest round-trip form, no newline.
inline void put_xyz(TextWriter& out, const Point3& p) {
  out.put_double(p.x);
  out.put(' ');
  out.put_double(p.y);
  out.put(' ');
  out.put_double(p.z);
}

/// Patch tag -> its 2D physical group: the tag itself when every tag is positive,
/// else 1, 2, ... in increasing tag order.
inline std::map<int, int> msh_physical_groups(const Model& model) {
  std::map<int, int> physical;
  for (const Patch& p : model.patches) physical.emplace(p.tag, 0);
  const bool tags_positive = physical.empty() || physical.begin()->first > 0;
  int next = 1;
  for (auto& [tag, number] : physical) number = tags_positive ? tag : next++;
  return physical;
}

/// A surface entity's bounding curves (tag = curve index + 1), signed, loop after
/// loop, running the way the patch's triangles do: a flipped patch's loops
/// backwards. Reading the file back gives the same, consistently oriented model.
inline std::vector<long long> msh_bounding_curves(const Patch& patch, bool flipped) {
  std::vector<long long> bounding;
  for (const Loop& loop : patch.loops) {
    const std::size_t first = bounding.size();
    for (const CurveRef& r : loop.curves) {
      const long long tag = static_cast<long long>(r.curve) + 1;
      bounding.push_back(r.reversed != flipped ? -tag : tag);
    }
    if (flipped) std::reverse(bounding.begin() + static_cast<std::ptrdiff_t>(first), bounding.end());
  }
  return bounding;
}

/// " lo_x lo_y lo_z hi_x hi_y hi_z": an entity's box over the points that
/// for_each_point(add) adds (zeros when it adds none).
template <class ForEachPoint>
void put_msh_box(TextWriter& out, const Model& model, const ForEachPoint& for_each_point) {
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
  for (const double c : {lo[0], lo[1], lo[2], hi[0], hi[1], hi[2]}) {
    out.put(' ');
    out.put_double(c);
  }
}

}  // namespace sdmesh::detail
