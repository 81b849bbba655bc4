// `sdmesh-mpi batch`: the inputs of a list handed out by rank 0 to whichever rank
// asks next, largest first (distributed/commands.h).
#include <algorithm>
#include <atomic>
#include <mutex>
#include <thread>

#include "distributed/comm.h"
#include "distributed/commands.h"

namespace sdmesh::distributed {
namespace {

/// One job as mesh_files() runs it on one node, on this rank's threads.
FileResult run_one(const FileJob& job, const FilesOptions& options) {
  FilesOptions one;
  one.threads = options.threads;
  one.max_at_once = 1;
  one.keep_going = true;
  one.mesh = options.mesh;
  try {
    return mesh_files({job}, one).files.front();
  } catch (...) {
    const Failure f = describe_failure(std::current_exception());
    FileResult r;
    r.status = f.status;
    r.message = f.message;
    return r;
  }
}

void put_result(ByteWriter& out, const FileResult& r) {
  out.put(r.status);
  out.put(r.message);
  out.put<std::uint64_t>(r.n_points);
  out.put<std::uint64_t>(r.n_triangles);
  out.put(r.seconds);
  out.put<std::uint8_t>(r.departed);
}

FileResult get_result(ByteReader& in) {
  FileResult r;
  r.status = in.get<FileStatus>();
  r.message = in.get_string();
  r.n_points = static_cast<std::size_t>(in.get<std::uint64_t>());
  r.n_triangles = static_cast<std::size_t>(in.get<std::uint64_t>());
  r.seconds = in.get<double>();
  r.departed = in.get<std::uint8_t>() != 0;
  return r;
}

}  // namespace

cli::BatchRun batch_on_ranks(const std::vector<FileJob>& jobs, const FilesOptions& options) {
  cli::BatchRun run;
  run.result.files.resize(jobs.size());
  run.where.resize(jobs.size());
  ByteWriter command;
  command.put(Command::kBatch);
  command.put<std::int32_t>(options.threads);
  command.put(options.mesh.orientation);
  broadcast(command.bytes());

  // Largest input first (file size; ties: list order), one at a time to whoever asks.
  const std::vector<std::size_t> order = cli::largest_first(cli::input_sizes(jobs));

  std::mutex mutex;  // guards next, n_finished, the results and progress calls
  std::size_t next = 0, n_finished = 0;
  std::atomic<bool> stop{false};
  const auto take = [&]() -> long {
    const std::lock_guard<std::mutex> lock(mutex);
    if (stop.load() || next == order.size()) return -1;
    return static_cast<long>(order[next++]);
  };
  const auto finish = [&](std::size_t i, const FileResult& r, int by) {
    const std::lock_guard<std::mutex> lock(mutex);
    run.result.files[i] = r;
    run.where[i] = "rank " + std::to_string(by);
    if (r.status != FileStatus::ok && !options.keep_going) stop.store(true);
    ++n_finished;
    if (options.progress) options.progress(i, r, n_finished);
  };
  // Rank 0 meshes too, on a thread of its own; this thread only answers the ranks.
  std::thread local([&] {
    for (long i; (i = take()) >= 0;) finish(static_cast<std::size_t>(i), run_one(jobs[static_cast<std::size_t>(i)], options), 0);
  });
  for (int active = n_ranks() - 1; active > 0;) {
    int from = -1;
    const Bytes request = receive(from, kTagRequest);
    ByteReader in(request);
    if (in.get<std::uint8_t>() != 0) {
      const auto i = static_cast<std::size_t>(in.get<std::uint64_t>());
      finish(i, get_result(in), from);
    }
    ByteWriter reply;
    const long i = take();
    if (i < 0) {
      reply.put<std::uint8_t>(0);  // nothing more: this rank is done
      --active;
    } else {
      reply.put<std::uint8_t>(1);
      reply.put<std::uint64_t>(static_cast<std::uint64_t>(i));
      reply.put(jobs[static_cast<std::size_t>(i)].input);
      reply.put(jobs[static_cast<std::size_t>(i)].output);
    }
    send(from, kTagReply, reply.bytes());
  }
  local.join();
  run.result.status = batch_status(run.result.files, options.keep_going);
  return run;
}

void serve_batch(ByteReader& message) {
  FilesOptions options;
  options.threads = message.get<std::int32_t>();
  options.mesh.orientation = message.get<Orientation>();
  ByteWriter request;
  request.put<std::uint8_t>(0);  // ready, no result yet
  for (;;) {
    send(0, kTagRequest, request.bytes());
    int from = 0;
    const Bytes reply = receive(from, kTagReply);
    ByteReader in(reply);
    if (in.get<std::uint8_t>() == 0) return;
    const auto i = in.get<std::uint64_t>();
    FileJob job;
    job.input = in.get_string();
    job.output = in.get_string();
    request = ByteWriter();
    request.put<std::uint8_t>(1);
    request.put(i);
    put_result(request, run_one(job, options));
  }
}

}  // namespace sdmesh::distributed
