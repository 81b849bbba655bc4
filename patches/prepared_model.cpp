#include "patches/prepared_model.h"

namespace sdmesh::detail {

std::size_t PreparedModel::size(std::size_t p) const {
  std::size_t n = interior[p].size();
  for (const auto& loop : loops[p]) n += loop.size();
  return n + embedded[p].size();
}

PreparedModel prepare_model(const Model& model) {
  PreparedModel out;
  out.model = &model;
  const std::size_t P = model.patches.size();
  out.loops.resize(P);
  for (std::size_t p = 0; p < P; ++p) out.loops[p] = patch_loops(model, p);
  out.interior = interior_points(model);
  for (const auto& list : out.interior) out.n_owned += list.size();
  out.embedded.resize(model.patches.size());
  for (std::size_t p = 0; p < model.patches.size(); ++p)
    if (!model.patches[p].embedded.empty()) out.embedded[p] = embedded_segments(model, p);
  out.plane = is_plane(model);
  return out;
}

}  // namespace sdmesh::detail
