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

}  // namespace sdmesh::detail
