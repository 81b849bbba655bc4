#pragma once
/// The progress of a reader (bytes) or a writer (records): a callback with (done,
/// total), never decreasing, one call at a time, about a thousand calls at most.
#include <algorithm>
#include <atomic>
#include <cstddef>
#include <functional>
#include <mutex>

#include <sdmesh/io.h>

namespace sdmesh::detail {

/// Counts units done out of a total known up front and calls report(done, total)
/// when another thousandth is done, and once with (total, total) at finish().
/// Serial callers say where they stand (at()); parallel ones add what a chunk did
/// (add()), relaxed: a worker that finds the callback busy does not wait. Costs a
/// compare per at() when there is no callback or no new thousandth.
class ProgressTicker {
 public:
  using Report = std::function<void(std::size_t done, std::size_t total)>;
  static constexpr std::size_t kCalls = 1000;

  /// report may be null or empty (then nothing is called).
  ProgressTicker(const Report* report, std::size_t total)
      : report_(report && *report ? report : nullptr), total_(total), step_(std::max<std::size_t>(1, total / kCalls)) {
    next_.store(report_ ? step_ : static_cast<std::size_t>(-1), std::memory_order_relaxed);
  }

  /// A serial caller stands at `done` units (positions that grow; add() goes on from
  /// here).
  void at(std::size_t done) {
    done_.store(done, std::memory_order_relaxed);
    if (done >= next_.load(std::memory_order_relaxed)) call(std::min(done, total_));
  }
  /// n more units done, from any thread (after the last at()).
  void add(std::size_t n) {
    const std::size_t done = done_.fetch_add(n, std::memory_order_relaxed) + n;
    if (done >= next_.load(std::memory_order_relaxed)) call(std::min(done, total_));
  }
  /// Everything done: the last call, (total, total), once.
  void finish() {
    if (!report_) return;
    const std::lock_guard<std::mutex> lock(mutex_);
    if (finished_) return;
    finished_ = true;
    last_ = total_;
    (*report_)(total_, total_);
  }
  std::size_t total() const { return total_; }

 private:
  void call(std::size_t done) {
    if (!report_) return;
    std::unique_lock<std::mutex> lock(mutex_, std::try_to_lock);
    if (!lock.owns_lock() || finished_ || done <= last_ || done >= total_) return;  // total: finish()'s
    last_ = done;
    next_.store(done + step_, std::memory_order_relaxed);
    (*report_)(done, total_);
  }

  const Report* report_;
  std::size_t total_, step_;
  std::atomic<std::size_t> next_;  // the next `done` worth a call (a stale read costs a try_lock)
  std::atomic<std::size_t> done_{0};
  std::mutex mutex_;
  std::size_t last_ = 0;
  bool finished_ = false;
};

/// A parse's ticker report (bytes parsed, the text's size) as ReadOptions::progress
/// wants it: the file is in memory by then. Empty when progress is.
inline ProgressTicker::Report parse_report(const std::function<void(const ReadProgress&)>& progress) {
  if (!progress) return {};
  return [&progress](std::size_t parsed, std::size_t size) {
    ReadProgress r;
    r.bytes_loaded = r.n_bytes = size;
    r.bytes_parsed = parsed;
    r.fraction = size > 0 ? 0.5 + 0.5 * static_cast<double>(parsed) / static_cast<double>(size) : 1.0;
    progress(r);
  };
}

}  // namespace sdmesh::detail
