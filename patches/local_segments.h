#pragma once
/// A patch's embedded segments in its local indices, for the plane and the surface
/// domains alike.
#include <array>
#include <cstdint>
#include <vector>

#include "core/edge_map.h"

namespace sdmesh::detail {

/// The segments (model point indices) in local indices: each end through local_of
/// (model index -> local index); an end not there yet is numbered next
/// (global.size()), recorded in local_of and handed to add(g), which appends it to
/// global. So a point where chains meet, close or touch a loop gets one index.
template <class Add>
std::vector<std::array<std::uint32_t, 2>> local_segments(const std::vector<std::array<std::uint32_t, 2>>& segments,
                                                         EdgeMap& local_of, const std::vector<std::uint32_t>& global,
                                                         Add&& add) {
  std::vector<std::array<std::uint32_t, 2>> out;
  out.reserve(segments.size());
  for (const auto& c : segments) {
    std::array<std::uint32_t, 2> local{};
    for (int k = 0; k < 2; ++k) {
      std::uint32_t at = local_of.find(c[k]);
      if (at == EdgeMap::kNone) {
        at = static_cast<std::uint32_t>(global.size());
        local_of.insert(c[k], at);
        add(c[k]);
      }
      local[k] = at;
    }
    out.push_back(local);
  }
  return out;
}

}  // namespace sdmesh::detail
