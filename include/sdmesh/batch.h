#pragma once
/// Meshing a list of input files: each is read, meshed, validated and written, on
/// the library's TBB arena (what `sdmesh batch` does).
#include <atomic>
#include <cstddef>
#include <exception>
#include <functional>
#include <string>
#include <vector>

#include <sdmesh/mesh.h>

namespace sdmesh {

/// How one input of mesh_files() ended (in brackets: the `sdmesh` exit code).
enum class FileStatus {
  ok,           ///< read, meshed, validated and written (0)
  bad_input,    ///< missing, unreadable, malformed or invalid input: InputError, IoError reading (2)
  mesh_failed,  ///< meshing failed (MeshError) or the mesh failed validation (3)
  failed,       ///< anything else: the output could not be written, out of memory, cancelled (1)
  not_started,  ///< never started: an earlier input failed without keep_going, or cancel was raised
};

/// A failure as a status and a one-paragraph message.
struct Failure {
  FileStatus status = FileStatus::failed;
  std::string message;
};

/// What an exception means for a run: InputError -> bad_input (its message);
/// IoError -> bad_input when `reading`, else failed; MeshError -> mesh_failed
/// ("meshing failed: " + its message); Cancelled, std::bad_alloc ("out of memory"),
/// any other exception (what()) or non-exception ("unknown failure") -> failed.
/// Precondition: error is not null.
Failure describe_failure(const std::exception_ptr& error, bool reading = false);

/// One input file (.mpc, .poly or .msh, as read_model() reads) and the mesh file to
/// write for it (an extension write_mesh() writes).
struct FileJob {
  std::string input;
  std::string output;
};

/// What became of one FileJob.
struct FileResult {
  FileStatus status = FileStatus::not_started;
  /// Empty when ok; else the error: InputError's or IoError's message, "meshing
  /// failed: ...", "validation failed: " + describe_failures() of the report.
  std::string message;
  std::size_t n_points = 0;     ///< points read (0 when reading failed)
  std::size_t n_triangles = 0;  ///< triangles meshed (0 when meshing failed)
  double seconds = 0;           ///< wall time of read + mesh + validate + write
  /// Some patch departed from the plain Algorithm 3 (a non-zero n_repair_flips,
  /// n_deferred, n_reach_growths, n_recovered_regions or n_recovered_points).
  bool departed = false;
};

/// Options of mesh_files(); every field documents its default.
struct FilesOptions {
  /// Worker threads in all, >= 0; 0 = all cores. Split evenly over the inputs
  /// meshed at once (at least 1 each).
  int threads = 0;
  int max_at_once = 2;  ///< inputs meshed at once, >= 1
  /// false: no new input starts after the first failure (those running finish).
  /// true: every input is meshed whatever the others do.
  bool keep_going = false;
  /// The options of each mesh() call; `threads` and `cancel` are set by mesh_files,
  /// `validate` is off (validate() runs on every mesh anyway). `progress` is passed
  /// on: each mesh() serializes its own calls, but inputs meshed at once may call it
  /// at the same time.
  Options mesh;
  /// Called after each input finishes, from a worker thread, one call at a time:
  /// the job's index, its result and how many inputs have finished. Must not throw.
  std::function<void(std::size_t index, const FileResult& result, std::size_t n_finished)> progress;
  /// When set to true (from any thread), no new input starts and the running ones
  /// stop within a few hundred front steps (status failed, "meshing cancelled").
  const std::atomic<bool>* cancel = nullptr;
};

/// The results of mesh_files(), one per job, in the jobs' order.
struct FilesResult {
  std::vector<FileResult> files;
  /// ok when every input is ok; with keep_going the most severe failure (failed
  /// over mesh_failed over bad_input), otherwise the first failed input's in the
  /// jobs' order.
  FileStatus status = FileStatus::ok;
  std::size_t n_ok() const;
};

/// The status of a whole run from its inputs' results (mesh_files()'s rule, for
/// front-ends that run a list in pieces: shards, resumed runs, MPI ranks): ok when
/// every input is ok; with keep_going the most severe failure (failed over
/// mesh_failed over bad_input), otherwise the first failed input's in the list's
/// order; failed when every input that ran is ok but some never started.
FileStatus batch_status(const std::vector<FileResult>& files, bool keep_going);

/// Reads, meshes (mesh()), validates (validate()) and writes (write_mesh(), atomic)
/// every job's input, up to options.max_at_once at once on a TBB arena, each input
/// in its own arena of its share of the threads; inputs start in the jobs' order.
/// A failing input is its result, never an exception: it leaves no output file and
/// never costs another input its output. The written files do not depend on the
/// thread count. Throws InputError before anything is read when two jobs name the
/// same output (or an output is an input), an output has an extension write_mesh()
/// does not write, options.threads < 0 or options.max_at_once < 1.
FilesResult mesh_files(const std::vector<FileJob>& jobs, const FilesOptions& options = {});

}  // namespace sdmesh
