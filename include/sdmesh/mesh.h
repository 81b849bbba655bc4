#pragma once
/// Meshing a model: the entry point for host applications.
#include <array>
#include <atomic>
#include <functional>
#include <memory>
#include <cstdint>
#include <string>
#include <vector>

#include <sdmesh/model.h>

namespace sdmesh {

class TriMesh;  // sdmesh/trimesh.h (OpenMesh)

/// Where a mesh() call stands, passed to Options::progress. Every field only grows
/// from one call to the next.
struct Progress {
  /// points_placed / n_points, 0..1: the share of the patches' points placed (1
  /// once every patch is done).
  double fraction = 0;
  std::size_t patches_done = 0;   ///< patches finished
  std::size_t n_patches = 0;      ///< patches being meshed
  /// Points placed: every point of a finished patch, and of a running one those its
  /// front has met so far (updated every 256 front steps; at most its points). A
  /// point on a seam counts once for each patch it bounds.
  std::size_t points_placed = 0;
  std::size_t n_points = 0;       ///< the patches' points summed (loop + interior, seams once per patch)
};

/// Which way the triangles of each connected part face (Options::orientation).
enum class Orientation {
  outward,  ///< closed parts enclose a positive volume (normals out); open parts as `loops`
  inward,   ///< closed parts enclose a negative volume (normals in); open parts as `loops`
  loops,    ///< seam consistency only: the larger-area side keeps its loops' way
};

/// Options of mesh(); every field documents its default.
struct Options {
  int threads = 0;                ///< worker threads; 0 = all cores (a task_arena of this many)
  bool validate = true;           ///< fill each PatchReport's angle and Delaunay figures (plane)
  /// Called after each patch finishes, and every progress_seconds while patches
  /// are meshed when more points were placed (so that one big patch moves too),
  /// from a worker thread or mesh()'s own progress thread, one call at a time
  /// (serialized by mesh()), never going back; empty = no calls (and no thread).
  /// It must not throw.
  std::function<void(const Progress&)> progress;
  /// How often progress is polled while patches are meshed, seconds; 0 = after each
  /// patch only. The counters behind it cost a relaxed add every 256 front steps.
  double progress_seconds = 0.1;
  /// When set to true (from any thread), mesh() stops within a few hundred front
  /// steps and throws Cancelled; nullptr = never. The flag must outlive the call.
  const std::atomic<bool>* cancel = nullptr;
  /// Build MeshResult::mesh, the stitched OpenMesh mesh (orientation is made
  /// consistent across seams either way).
  bool stitch = true;
  /// false (default): the first failing patch (in patch order) throws MeshError.
  /// true: a failing patch keeps its error in its PatchReport and contributes no
  /// triangles; the other patches are meshed, oriented and stitched as usual.
  bool keep_going = false;
  /// outward (default): every closed part (no free edge) has its normals outward;
  /// inward: inward; loops: no volume rule. In every mode the patches of a part are
  /// first made to run each seam once each way, the side of the part with the
  /// larger area (sum of triangle areas; tie: the side of its lowest patch) keeping
  /// its loops' orientation. See MeshResult::parts.
  Orientation orientation = Orientation::outward;
  /// A patch of at least this many points is cut in two along a corridor of its
  /// own triangles (those crossing a plane through its median point), and so is each
  /// piece while it is this big; the pieces are meshed on tasks of their own, so that
  /// one big patch keeps every thread busy (docs/performance.md, "One big patch").
  /// A size, not a thread count: the output is the same at any number of threads.
  /// 0 = never cut.
  std::size_t split_points = std::size_t{1} << 18;
};

/// What happened to one patch.
struct PatchReport {
  std::size_t n_points = 0;       ///< points of the patch (loop + interior)
  std::size_t n_triangles = 0;
  double seconds = 0;             ///< wall time meshing this patch
  /// Wall time this patch's task then spent on its part of the OpenMesh mesh (its
  /// half-edges and face normals; 0 without Options::stitch). Stitching costs this,
  /// summed over the patches and spread over the threads, plus seconds_stitch.
  double seconds_stitch = 0;
  double min_angle_deg = 0;       ///< smallest triangle angle, degrees
  std::size_t n_delaunay_violations = 0;  ///< interior edges failing the (exact) Delaunay test
  // How far the surface mesher (Algorithm 3) departed from the plain algorithm
  // (docs/algorithm3.md); all 0 for plane patches and on clean clouds.
  std::size_t n_repair_flips = 0;       ///< edges flipped after meshing to mend Definition 4 d)
  std::size_t n_deferred = 0;           ///< times a front segment was put aside to retry later
  std::size_t n_reach_growths = 0;      ///< times a stalled front widened the search reach
  std::size_t n_recovered_regions = 0;  ///< regions of a stalled front filled by the recovery
  std::size_t n_recovered_points = 0;   ///< points in those regions
  std::string error;              ///< empty on success
};

/// Why the patches in OrientedPart::flipped run against their loops.
enum class FlipReason {
  none,     ///< no patch of the part was flipped
  seams,    ///< they ran a seam the same way as a neighbour: the smaller-area side was flipped
  outward,  ///< the part is closed and enclosed a negative volume: every patch was turned
  inward,   ///< Orientation::inward: the closed part enclosed a positive volume, every patch turned
};

/// "none", "seams", "outward" or "inward": the reason's name in reports.
const char* flip_reason_name(FlipReason reason);

/// One connected part of the patch graph (patches joined by seams) and how it was
/// oriented; volumes are signed (> 0: normals outward), in the model's units cubed.
struct OrientedPart {
  std::vector<std::uint32_t> patches;  ///< its patches, ascending
  std::vector<std::uint32_t> flipped;  ///< those of `patches` in flipped_patches, ascending
  bool closed = false;                 ///< no free edge: the part encloses a volume
  double area = 0;                     ///< sum of its triangles' areas
  /// Closed parts: the volume after the seam rule, before the volume rule (what
  /// Orientation::loops gives); 0 for open parts.
  double volume_before = 0;
  double volume_after = 0;             ///< closed parts: the volume as output; 0 for open parts
  FlipReason reason = FlipReason::none;
};

/// The triangles of every patch, in global point indices, counter-clockwise seen
/// from the patch normal and consistently oriented across seams (see
/// flipped_patches and Options::orientation); triangles of patch p come before
/// those of p+1.
struct MeshResult {
  std::vector<std::array<std::uint32_t, 3>> triangles;
  std::vector<std::uint32_t> triangle_patch;  ///< per triangle: patch index
  std::vector<PatchReport> patches;
  /// Patches whose triangles were reversed against their loops' orientation, so
  /// that every seam is run once each way and closed parts face as
  /// Options::orientation asks, ascending (why: `parts`).
  std::vector<std::uint32_t> flipped_patches;
  /// The connected parts of the patch graph, ordered by their lowest patch; every
  /// patch is in exactly one (a failed patch, without triangles, alone and open).
  std::vector<OrientedPart> parts;
  /// The stitched half-edge mesh (Options::stitch): vertex i = model point i, face f
  /// = triangles[f], properties as sdmesh/trimesh.h says (include it to use the
  /// mesh). Null when not asked for.
  std::shared_ptr<TriMesh> mesh;
  /// Wall time of meshing all patches (each patch's task also builds its own
  /// half-edges for `mesh`: PatchReport::seconds_stitch, inside this time).
  double seconds_mesh = 0;
  /// Wall time after that: orienting across seams, assembling the triangles and
  /// `mesh` from the patches' half-edges.
  double seconds_stitch = 0;
};

/// Meshes every patch of the model (check_model() is called first). Safe to call
/// from several host threads at once (no shared mutable state).
/// Throws InputError for invalid geometry (self-intersecting loops, a hole outside
/// its outer loop, duplicate points) or a patch graph that cannot be oriented
/// (Moebius-like), MeshError when a patch cannot be finished (unless
/// Options::keep_going) or OpenMesh refuses a face, Cancelled when Options::cancel
/// was raised.
MeshResult mesh(const Model& model, const Options& options = {});

}  // namespace sdmesh
