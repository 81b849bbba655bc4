#pragma once
// A one-line progress bar on stderr for the CLI's long commands (mesh, batch),
// drawn only when stderr is a terminal: "sdmesh: meshing [=======>    ] 63%  5/8
// patches  2.4 s". A ticker thread redraws it every quarter second so that the
// elapsed time moves while one large patch is meshed. Thread safe.
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <mutex>
#include <string>
#include <thread>

namespace sdmesh::cli {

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
