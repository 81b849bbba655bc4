// mesh_files (sdmesh/batch.h): a list of inputs read, meshed, validated and written,
// a few at once on a TBB arena, each input's failure kept as its own result.
#include <sdmesh/batch.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <memory>
#include <mutex>
#include <new>
#include <set>

#include <tbb/global_control.h>
#include <tbb/info.h>
#include <tbb/task_arena.h>
#include <tbb/task_group.h>

#include <sdmesh/error.h>
#include <sdmesh/io.h>
#include <sdmesh/validate.h>

#include "io/write_file_atomic.h"

namespace sdmesh {
namespace {

namespace fs = std::filesystem;

bool departed(const MeshResult& result) {
  for (const PatchReport& r : result.patches)
    if (r.n_repair_flips || r.n_deferred || r.n_reach_growths || r.n_recovered_regions || r.n_recovered_points)
      return true;
  return false;
}

/// How bad a failure is for keep_going's exit status: failed over mesh_failed over bad_input.
int severity(FileStatus s) {
  switch (s) {
    case FileStatus::failed: return 3;
    case FileStatus::mesh_failed: return 2;
    case FileStatus::bad_input: return 1;
    default: return 0;
  }
}

/// Refuses, before anything is read, jobs that would write the same file twice or
/// over an input, or in a format write_mesh() does not know.
void check_jobs(const std::vector<FileJob>& jobs, const FilesOptions& options) {
  if (options.threads < 0) throw InputError("", 0, "thread count must be >= 0");
  if (options.max_at_once < 1) throw InputError("", 0, "inputs at once must be >= 1");
  std::set<fs::path> inputs;
  for (const FileJob& job : jobs) inputs.insert(fs::path(job.input).lexically_normal());
  std::set<fs::path> outputs;
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    const std::string& out = jobs[i].output;
    const std::string ext = detail::lowercase_extension(out);
    if (ext != ".obj" && ext != ".off" && ext != ".ply" && ext != ".stl" && ext != ".msh" && ext != ".vtk")
      throw InputError(out, 0, "input " + std::to_string(i + 1) +
                                   ": output must end in .obj, .off, .ply, .stl, .msh or .vtk");
    const fs::path normal = fs::path(out).lexically_normal();
    if (inputs.count(normal)) throw InputError(out, 0, "input " + std::to_string(i + 1) + ": output is an input");
    if (!outputs.insert(normal).second)
      throw InputError(out, 0, "input " + std::to_string(i + 1) + ": output written by an earlier input too");
  }
}

/// Reads, meshes, validates and writes one job into result; never throws.
void run_job(const FileJob& job, const Options& mesh_options, FileResult& result) {
  const auto start = std::chrono::steady_clock::now();
  bool reading = true;
  try {
    const Model model = read_model(job.input);
    reading = false;
    result.n_points = model.n_points();
    const MeshResult mesh_result = mesh(model, mesh_options);
    result.n_triangles = mesh_result.triangles.size();
    result.departed = departed(mesh_result);
    for (const PatchReport& r : mesh_result.patches)  // mesh() throws these itself; stay honest if not
      if (!r.error.empty()) throw MeshError(static_cast<int>(&r - mesh_result.patches.data()), r.error);
    const ValidationReport v = validate(model, mesh_result);
    if (!v.ok()) {
      result.status = FileStatus::mesh_failed;
      result.message = "validation failed: " + describe_failures(v);
    } else {
      try {
        write_mesh(job.output, model, mesh_result);
        result.status = FileStatus::ok;
      } catch (const InputError& e) {
        result.status = FileStatus::failed;  // cannot happen for a validated mesh and a checked extension
        result.message = e.what();
      }
    }
  } catch (...) {
    const Failure f = describe_failure(std::current_exception(), reading);
    result.status = f.status;
    result.message = f.message;
  }
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

Failure describe_failure(const std::exception_ptr& error, bool reading) {
  try {
    std::rethrow_exception(error);
  } catch (const InputError& e) {
    return {FileStatus::bad_input, e.what()};  // "file: line N: problem"
  } catch (const IoError& e) {
    return {reading ? FileStatus::bad_input : FileStatus::failed, e.what()};
  } catch (const MeshError& e) {
    return {FileStatus::mesh_failed, std::string("meshing failed: ") + e.what()};
  } catch (const std::bad_alloc&) {
    return {FileStatus::failed, "out of memory"};
  } catch (const std::exception& e) {
    return {FileStatus::failed, e.what()};  // Cancelled too
  } catch (...) {
    return {FileStatus::failed, "unknown failure"};
  }
}

FileStatus batch_status(const std::vector<FileResult>& files, bool keep_going) {
  FileStatus status = FileStatus::ok;
  for (const FileResult& f : files) {
    if (f.status == FileStatus::ok || f.status == FileStatus::not_started) continue;
    if (!keep_going) {
      status = f.status;  // the first failed input in the jobs' order
      break;
    }
    if (severity(f.status) > severity(status)) status = f.status;
  }
  // Inputs left out by a cancel fail the run even when every one that ran is ok.
  const bool left_out = std::any_of(files.begin(), files.end(),
                                    [](const FileResult& f) { return f.status == FileStatus::not_started; });
  if (status == FileStatus::ok && left_out) status = FileStatus::failed;
  return status;
}

std::size_t FilesResult::n_ok() const {
  return static_cast<std::size_t>(
      std::count_if(files.begin(), files.end(), [](const FileResult& f) { return f.status == FileStatus::ok; }));
}

FilesResult mesh_files(const std::vector<FileJob>& jobs, const FilesOptions& options) {
  check_jobs(jobs, options);
  FilesResult result;
  result.files.resize(jobs.size());
  if (jobs.empty()) return result;

  const int total = options.threads > 0 ? options.threads : std::max(1, tbb::info::default_concurrency());
  const int at_once = static_cast<int>(
      std::min<std::size_t>({static_cast<std::size_t>(options.max_at_once), jobs.size(),
                             static_cast<std::size_t>(total)}));
  Options mesh_options = options.mesh;
  mesh_options.threads = std::max(1, total / at_once);
  mesh_options.validate = false;
  mesh_options.cancel = options.cancel;

  // Inputs start in the jobs' order from a shared counter; each writes only its own
  // result, so the table never shows the order of completion.
  std::atomic<std::size_t> next{0};
  std::atomic<bool> stop{false};
  std::mutex progress_mutex;
  std::size_t n_finished = 0;
  const auto cancelled = [&] { return options.cancel && options.cancel->load(std::memory_order_relaxed); };
  const auto worker = [&] {
    for (;;) {
      if (stop.load() || cancelled()) return;
      const std::size_t i = next.fetch_add(1);
      if (i >= jobs.size()) return;
      FileResult& r = result.files[i];
      // Reading and validation run in parallel too: the whole input on its share.
      tbb::task_arena(mesh_options.threads).execute([&] { run_job(jobs[i], mesh_options, r); });
      if (r.status != FileStatus::ok && !options.keep_going) stop.store(true);
      if (options.progress) {
        const std::lock_guard<std::mutex> lock(progress_mutex);
        options.progress(i, r, ++n_finished);
      }
    }
  };
  // An arena wider than the machine needs the process-wide limit raised meanwhile.
  std::unique_ptr<tbb::global_control> limit;
  if (static_cast<std::size_t>(total) >
      tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism))
    limit = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism,
                                                  static_cast<std::size_t>(total));
  tbb::task_arena arena(at_once);
  arena.execute([&] {
    tbb::task_group group;
    for (int k = 1; k < at_once; ++k) group.run(worker);
    worker();
    group.wait();
  });

  result.status = batch_status(result.files, options.keep_going);
  return result;
}

}  // namespace sdmesh
