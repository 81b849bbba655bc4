// The CLI's progress bar (apps/progress_bar.h).
#include "apps/progress_bar.h"

#include <sys/ioctl.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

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
  const auto now = std::chrono::steady_clock::now();
  const double f = std::clamp(fraction, 0.0, 1.0);
  // Redraw for a new stage or percentage, a new note at most every 0.1 s: a
  // callback called a thousand times a stage draws about a hundred lines.
  const bool new_stage = stage != stage_;
  const bool draw = new_stage || std::floor(f * 100) != std::floor(fraction_ * 100) ||
                    (note != note_ && now - drawn_ >= std::chrono::milliseconds(100));
  if (new_stage) stage_start_ = now;
  stage_ = stage;
  fraction_ = f;
  note_ = note;
  if (draw) draw_locked();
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

double seconds_left(double seconds, double fraction) {
  if (!(seconds >= 0.5) || !(fraction >= 0.02) || fraction >= 1) return -1;
  return seconds * (1 - fraction) / fraction;
}

namespace {

std::string seconds_text(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, s < 10 ? "%.1f s" : "%.0f s", s);
  return buf;
}

}  // namespace

std::string progress_line(const std::string& stage, double fraction, const std::string& note,
                          double stage_seconds, double total_seconds) {
  constexpr int kWidth = 24;
  fraction = std::clamp(fraction, 0.0, 1.0);
  const int filled = static_cast<int>(std::floor(fraction * kWidth));
  std::string bar(kWidth, ' ');
  for (int i = 0; i < filled; ++i) bar[static_cast<std::size_t>(i)] = '=';
  if (filled < kWidth) bar[static_cast<std::size_t>(filled)] = '>';
  char pct[8];
  std::snprintf(pct, sizeof pct, "%3d%%", static_cast<int>(std::floor(fraction * 100)));
  std::string line = "sdmesh: " + stage + " [" + bar + "] " + pct;
  if (!note.empty()) line += "  " + note;
  line += "  " + seconds_text(stage_seconds);
  const double left = seconds_left(stage_seconds, fraction);
  if (left >= 0) line += ", about " + seconds_text(left) + " left";
  line += " (" + seconds_text(total_seconds) + " in all)";
  return line;
}

void ProgressBar::draw_locked() {
  const auto now = std::chrono::steady_clock::now();
  std::string line = progress_line(stage_, fraction_, note_, std::chrono::duration<double>(now - stage_start_).count(),
                                   std::chrono::duration<double>(now - start_).count());
  // Longer than the terminal is wide, the line would wrap and "\r" not reach its start.
  winsize ws{};
  if (::ioctl(2, TIOCGWINSZ, &ws) == 0 && ws.ws_col > 1 && line.size() >= ws.ws_col) line.resize(ws.ws_col - 1u);
  std::fprintf(stderr, "\r\033[K%s", line.c_str());
  std::fflush(stderr);
  drawn_ = now;
}

void ProgressBar::clear_locked() { std::fprintf(stderr, "\r\033[K"); }

}  // namespace sdmesh::cli
