#pragma once
/// validate()'s parallel passes: work cut into blocks of a fixed size, each block's
/// findings in its own slot, merged in block order afterwards. Counts are sums of
/// integers and messages are the first ones in item order, so the report does not
/// depend on how many threads ran the blocks or in which order they finished.
#include <algorithm>
#include <atomic>
#include <cstddef>
#include <functional>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

namespace sdmesh::detail {

/// How many messages a ValidationReport keeps (the first ones).
constexpr std::size_t kMaxMessages = 20;

/// The first messages of one kind of finding, in the order of the items found.
/// Callers test wants() before building a message, so that a mesh with a million
/// findings builds only the few strings it keeps.
struct Notes {
  std::vector<std::string> first;
  bool wants() const { return first.size() < kMaxMessages; }
  void add(std::string message) {
    if (wants()) first.push_back(std::move(message));
  }
  /// Appends `later`'s messages (found after this block's) up to the limit.
  void append(const Notes& later) {
    for (const std::string& m : later.first) {
      if (!wants()) return;
      first.push_back(m);
    }
  }
};

/// Calls body(block, begin, end) for the blocks [k * size, min((k + 1) * size, n))
/// of 0..n in parallel (TBB, in the caller's arena); block k is its index into the
/// caller's slots.
template <class Body>
void for_blocks(std::size_t n, std::size_t size, const Body& body) {
  const std::size_t n_blocks = (n + size - 1) / size;
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n_blocks, 1), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t k = r.begin(); k != r.end(); ++k) body(k, k * size, std::min(n, (k + 1) * size));
  });
}

inline std::size_t n_blocks(std::size_t n, std::size_t size) { return (n + size - 1) / size; }

/// Work done so far out of a total fixed in advance, reported through a callback
/// with the share done (0..1, never decreasing), one call at a time; a worker that
/// finds the callback busy does not wait. Relaxed counting: callers add once a
/// block, thousands of items; a call when a thousandth more is done, at most.
class WorkTicker {
 public:
  static constexpr double kStep = 1e-3;
  WorkTicker(const std::function<void(double)>* report, double total) : report_(report), total_(total) {}

  void add(std::size_t units) {
    const std::size_t done = done_.fetch_add(units, std::memory_order_relaxed) + units;
    if (!report_ || !*report_ || !(total_ > 0)) return;
    std::unique_lock<std::mutex> lock(mutex_, std::try_to_lock);
    if (!lock.owns_lock()) return;
    const double fraction = std::min(1.0, static_cast<double>(done) / total_);
    if (fraction < last_ + kStep && (fraction < 1 || last_ >= 1)) return;
    last_ = fraction;
    (*report_)(fraction);
  }
  /// A new total, between passes (no add() running): the work ahead turned out
  /// smaller or larger. The share reported never goes back.
  void set_total(double total) { total_ = total; }
  /// The final 1.0 (once), from the calling thread after the parallel passes.
  void finish() {
    if (!report_ || !*report_) return;
    const std::lock_guard<std::mutex> lock(mutex_);
    if (last_ < 1) {
      last_ = 1;
      (*report_)(1.0);
    }
  }

 private:
  const std::function<void(double)>* report_;
  double total_;
  std::atomic<std::size_t> done_{0};
  std::mutex mutex_;
  double last_ = 0;
};

}  // namespace sdmesh::detail
