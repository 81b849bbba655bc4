// Options::progress while the patches are meshed (parallel/mesh_progress.h).
#include "parallel/mesh_progress.h"

#include <algorithm>
#include <chrono>
#include <exception>
#include <system_error>
#include <utility>

namespace sdmesh::detail {

MeshProgress::MeshProgress(const Options& options, std::vector<std::size_t> size, std::size_t n_patches)
    : options_(options), enabled_(static_cast<bool>(options.progress)), size_(std::move(size)) {
  if (!enabled_) return;
  placed_ = std::make_unique<std::atomic<std::size_t>[]>(size_.size());
  for (std::size_t p = 0; p < size_.size(); ++p) placed_[p].store(0, std::memory_order_relaxed);
  done_.assign(size_.size(), 0);
  last_.n_patches = n_patches;
  for (std::size_t s : size_) last_.n_points += s;
  if (!(options.progress_seconds > 0)) return;
  const auto interval = std::chrono::duration<double>(options.progress_seconds);
  try {
    poller_ = std::thread([this, interval] {
      std::unique_lock<std::mutex> lock(mutex_);
      while (!stopping_) {
        wake_.wait_for(lock, interval);
        if (stopping_) break;
        try {
          report_locked(false);
        } catch (...) {
          return;  // the callback must not throw; if it does, it is not called from here again
        }
      }
    });
  } catch (const std::system_error&) {
    // No thread to spare: progress after each patch only.
  }
}

MeshProgress::~MeshProgress() { stop(); }

void MeshProgress::stop() {
  if (!enabled_) return;
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  if (poller_.joinable()) poller_.join();
}

void MeshProgress::finished(std::size_t p) {
  if (!enabled_) return;
  const std::lock_guard<std::mutex> lock(mutex_);
  if (done_[p]) return;
  done_[p] = 1;
  ++last_.patches_done;
  report_locked(true);
}

// Finished patches count whole, running ones as far as their counters (each at most
// its patch's size: a piece's cut points count in both pieces); the sum never goes
// back (counters only grow, and a patch's share only grows when it finishes).
void MeshProgress::report_locked(bool patch_done) {
  std::size_t placed = 0;
  for (std::size_t p = 0; p < size_.size(); ++p)
    placed += done_[p] ? size_[p] : std::min(placed_[p].load(std::memory_order_relaxed), size_[p]);
  placed = std::max(placed, last_.points_placed);
  if (!patch_done && placed == last_.points_placed) return;
  last_.points_placed = placed;
  last_.fraction = last_.n_points > 0 ? static_cast<double>(placed) / static_cast<double>(last_.n_points)
                   : last_.n_patches > 0 ? static_cast<double>(last_.patches_done) / static_cast<double>(last_.n_patches)
                                         : 1.0;
  options_.progress(last_);
}

}  // namespace sdmesh::detail
