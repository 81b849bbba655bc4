#pragma once
/// Options::progress while mesh_patches() runs: after each patch, and every
/// Options::progress_seconds from a thread of its own that reads the points each
/// running patch's front has placed (a relaxed counter per patch that the meshers
/// bump every 256 front steps), so that one big patch moves the bar too.
#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include <sdmesh/mesh.h>

namespace sdmesh::detail {

class MeshProgress {
 public:
  /// size[p]: patch p's points (0 for a patch not meshed); n_patches: those meshed.
  /// Starts the polling thread when options.progress is set (where no thread can be
  /// had, progress is reported after each patch only).
  MeshProgress(const Options& options, std::vector<std::size_t> size, std::size_t n_patches);
  ~MeshProgress();  ///< stops the polling thread
  MeshProgress(const MeshProgress&) = delete;
  MeshProgress& operator=(const MeshProgress&) = delete;

  /// Patch p's counter of points placed, for its meshers (null without a callback).
  std::atomic<std::size_t>* placed(std::size_t p) { return enabled_ ? &placed_[p] : nullptr; }
  /// Patch p has finished: it counts whole from now on; reports.
  void finished(std::size_t p);
  /// Stops the polling thread (idempotent); no call after this returns, but from finished().
  void stop();

 private:
  void report_locked(bool patch_done);  // under mutex_

  const Options& options_;
  bool enabled_;
  std::vector<std::size_t> size_;
  std::unique_ptr<std::atomic<std::size_t>[]> placed_;
  std::vector<char> done_;  // under mutex_
  Progress last_;           // under mutex_: what was reported last
  std::mutex mutex_;
  std::condition_variable wake_;
  bool stopping_ = false;   // under mutex_
  std::thread poller_;
};

}  // namespace sdmesh::detail
