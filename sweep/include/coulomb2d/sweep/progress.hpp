#pragma once
// A progress line on a terminal: points done, rate, time left (stderr, redrawn in place at most
// four times a second). Silent when disabled (stderr is not a terminal, or --quiet).
#include <chrono>
#include <cstddef>
#include <mutex>

namespace coulomb2d::sweep {

class Progress {
public:
  /// `total` points in this run, of which `already` were done before it started (resume).
  Progress(std::size_t total, std::size_t already, bool enabled);
  /// One more point done; thread-safe.
  void tick();
  /// Clears the line.
  void finish();

private:
  void draw(bool force);
  std::size_t total_, already_, done_ = 0;
  bool enabled_;
  std::chrono::steady_clock::time_point start_, last_;
  std::mutex mutex_;
};

} // namespace coulomb2d::sweep
