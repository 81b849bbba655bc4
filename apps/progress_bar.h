#pragma once
// A one-line progress bar on stderr for the CLI's long commands (mesh, batch),
// drawn only when stderr is a terminal: "sdmesh: meshing [=======>    ]  63%  5/8
// patches  2.4 s, about 1.4 s left (6.0 s in all)": the stage's share done, its
// note, the seconds in the stage, an estimate of those left in it (from the pace
// so far, once it has run half a second and done 2%) and the seconds since the bar
// began. An update redraws it when the stage or the percentage changes (a new note
// alone: at most every 0.1 s), and a ticker thread every quarter second so that the
// times move between updates. The line is cut to the terminal's width. Thread safe.
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <mutex>
#include <string>
#include <thread>

namespace sdmesh::cli {

/// The bar's line for a stage (without the leading "\r" and line clearing): name,
/// share done (clamped to 0..1), note, seconds in the stage and since the start.
std::string progress_line(const std::string& stage, double fraction, const std::string& note,
                          double stage_seconds, double total_seconds);

/// The estimate of the seconds left in a stage that has run `seconds` and done
/// `fraction` at a steady pace; negative (no estimate) before half a second or 2%,
/// or when it is done.
double seconds_left(double seconds, double fraction);

class ProgressBar {
 public:
  /// enabled: draw at all (the caller passes isatty(stderr)).
  explicit ProgressBar(bool enabled);
  ~ProgressBar();  ///< clears the line and stops the ticker
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;

  /// The current stage ("reading", "meshing", ...), its fraction done (0..1) and a
  /// note shown after the percentage ("5/8 patches").
  void update(const std::string& stage, double fraction, const std::string& note = {});
  /// Prints a whole line above the bar (the bar is redrawn below it).
  void print_line(const std::string& line);
  /// Clears the bar for good (later calls draw nothing).
  void finish();
  bool enabled() const { return enabled_; }

 private:
  void draw_locked();
  std::chrono::steady_clock::time_point stage_start_ = std::chrono::steady_clock::now();
  std::chrono::steady_clock::time_point drawn_{};  // the last draw
  void clear_locked();

  bool enabled_;
  bool finished_ = false;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::thread ticker_;
  std::string stage_, note_;
  double fraction_ = 0;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

}  // namespace sdmesh::cli
