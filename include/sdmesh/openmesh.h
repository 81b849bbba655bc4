#pragma once
/// Stitching per-patch triangles into one OpenMesh half-edge mesh. mesh() does this
/// itself (Options::stitch); stitch() serves results made or changed by hand.
#include <cstdint>
#include <vector>

#include <sdmesh/mesh.h>
#include <sdmesh/model.h>
#include <sdmesh/trimesh.h>

namespace sdmesh {

/// What stitch() changed.
struct StitchReport {
  std::vector<std::uint32_t> flipped_patches;  ///< patches whose triangles were reversed, ascending
};

/// Makes the orientation consistent across seams (edges shared by two patches) and
/// turns closed parts as `orientation` asks (Options::orientation: per connected
/// part of the patch graph the side with the larger area keeps how its triangles
/// run, tie: the lowest-indexed patch's side; a closed part is then turned whole if
/// its volume has the wrong sign), then builds the half-edge mesh: vertex i is model
/// point i (every point, in order), faces are result.triangles in order. Flipped
/// patches have their triangles reversed in `result`; result.flipped_patches lists
/// the patches now running against their loops, result.parts what stitch() decided
/// (its `flipped` and `reason` relative to the triangles it was given).
/// The mesh carries a face property "patch_tag" (int, the patch's tag), a vertex
/// property "curve_point" (bool, owner == -1) and face normals; fetch a property with
/// mesh.get_property_handle(handle, "patch_tag").
/// Throws InputError when the patches cannot be oriented consistently (Moebius-like)
/// or result does not fit the model, MeshError when OpenMesh refuses a face (complex
/// edge, non-manifold vertex, repeated vertex); no face is dropped silently.
/// O(T + P + N) expected time (hashing the edges); not thread safe on one `result`.
TriMesh stitch(const Model& model, MeshResult& result, StitchReport* report = nullptr,
               Orientation orientation = Orientation::outward);

}  // namespace sdmesh
