#pragma once
/// Gmsh's embedded entities (`Curve{..} In Surface{..}`, `Point{..} In Surface{..}`,
/// gmsh.model.mesh.embed): a curve entity that bounds no surface, or a point entity
/// on no curve, whose nodes a surface's elements use, lies inside that surface.
/// The MSH reader notes which surface's elements use each edge between two curve
/// nodes and each curve node (CurveNodeUse), then embed_free_entities() makes such
/// curves constraints of that patch (Patch::embedded) and such points its interior
/// points. O(surface elements + curve points).
#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

#include <sdmesh/model.h>

namespace sdmesh::detail {

/// Per surface element, its corners that lie on curves or point entities (owner -1).
class CurveNodeUse {
 public:
  static constexpr int kSeveral = -2;  ///< used by the elements of more than one surface
  /// A surface element of surface `surface` (its index) with corners c[0..n), n 3 or 4;
  /// owner: per model point, its owner (-1 on a curve or a point entity).
  void add_element(int surface, const std::uint32_t* c, int n, const std::vector<int>& owner);
  /// The surface whose elements have edge ab (either way) or use node v; -1 none.
  int edge(std::uint32_t a, std::uint32_t b) const;
  int node(std::uint32_t v) const;
  bool any() const { return any_; }  ///< whether any surface element was read

 private:
  static void note(int& slot, int surface) { slot = slot == -1 || slot == surface ? surface : kSeveral; }
  std::unordered_map<std::uint64_t, int> edges_;
  std::unordered_map<std::uint32_t, int> nodes_;
  bool any_ = false;
};

/// For each curve of model that bounds no patch: where the surface elements have its
/// segments as edges, it becomes a curve embedded in that patch (an InputError when
/// the elements of two surfaces have them: such a curve bounds both and should be
/// listed as doing so); a file without surface elements places it by its nodes'
/// nearest owned point, where that point is within the curve's longest segment.
/// Curves in no surface stay free. Each point with owner -1 on no curve that one
/// surface's elements use becomes that patch's interior point. curve_name[c]:
/// how messages name curve c ("curve entity 7").
void embed_free_entities(Model& model, const CurveNodeUse& use, const std::vector<std::string>& curve_name);

}  // namespace sdmesh::detail
