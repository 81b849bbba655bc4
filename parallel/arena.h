#pragma once
/// The library's TBB arena of a given width: mesh() and mesh_files() run all their
/// work inside one, so a host's threads setting holds for every task they start.
#include <cstddef>
#include <memory>

#include <tbb/global_control.h>
#include <tbb/task_arena.h>

namespace sdmesh::detail {

class Arena {
 public:
  /// threads > 0: an arena of exactly that many threads (an arena wider than the
  /// machine needs the process-wide limit raised for the arena's life, otherwise TBB
  /// caps it and prints a warning); 0: the caller's own arena (all cores).
  explicit Arena(int threads) {
    if (threads <= 0) return;
    const auto width = static_cast<std::size_t>(threads);
    if (width > tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism))
      limit_ = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism, width);
    arena_ = std::make_unique<tbb::task_arena>(threads);
  }

  template <class Work>
  void run(const Work& work) {
    if (arena_) arena_->execute(work);
    else work();
  }

 private:
  std::unique_ptr<tbb::global_control> limit_;  // before arena_: outlives it
  std::unique_ptr<tbb::task_arena> arena_;
};

}  // namespace sdmesh::detail
