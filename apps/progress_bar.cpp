// The CLI's progress bar (apps/progress_bar.h).
#include "apps/progress_bar.h"

#include <algorithm>
#include <cmath>

namespace sdmesh::cli {

ProgressBar::ProgressBar(bool enabled) : enabled_(enabled) {
  if (!enabled_) return;
  try {
    ticker_ = std::thread([this] {
      std::unique_lock<std::mutex> lock(mutex_);
      while (!finished_) {
        wake_.wait_for(lock, std::chrono::milliseconds(250));
        if (!finished_ && !stage_.empty()) draw_locked();
      }
    });
  } catch (const std::system_error&) {
    // No thread to spare: the bar still redraws on every update.
  }
}

ProgressBar::~ProgressBar() { finish(); }

void ProgressBar::update(const std::string& stage, double fraction, const std::string& note) {
  if (!enabled_) return;
  const std::lock_guard<std::mutex> lock(mutex_);
  if (finished_) return;
  stage_ = stage;
  fraction_ = std::clamp(fraction, 0.0, 1.0);
  note_ = note;
  draw_locked();
}

void ProgressBar::print_line(const std::string& line) {
  if (!enabled_) return;
  const std::lock_guard<std::mutex> lock(mutex_);
  clear_locked();
  std::fprintf(stderr, "%s\n", line.c_str());
  if (!finished_ && !stage_.empty()) draw_locked();
  std::fflush(stderr);
}

void ProgressBar::finish() {
  if (!enabled_) return;
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (finished_) return;
    finished_ = true;
    clear_locked();
    std::fflush(stderr);
  }
  wake_.notify_all();
  if (ticker_.joinable()) ticker_.join();
}

void ProgressBar::draw_locked() {
  constexpr int kWidth = 30;
  const int filled = static_cast<int>(std::floor(fraction_ * kWidth));
  std::string bar(kWidth, ' ');
  for (int i = 0; i < filled; ++i) bar[static_cast<std::size_t>(i)] = '=';
  if (filled < kWidth) bar[static_cast<std::size_t>(filled)] = '>';
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  std::fprintf(stderr, "\r\033[Ksdmesh: %s [%s] %3d%%  %s  %.1f s", stage_.c_str(), bar.c_str(),
               static_cast<int>(std::floor(fraction_ * 100)), note_.c_str(), seconds);
  std::fflush(stderr);
}

void ProgressBar::clear_locked() { std::fprintf(stderr, "\r\033[K"); }

}  // namespace sdmesh::cli
