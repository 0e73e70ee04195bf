// The progress line (progress.hpp).
#include "coulomb2d/sweep/progress.hpp"

#include <cstdio>

namespace coulomb2d::sweep {

Progress::Progress(std::size_t total, std::size_t already, bool enabled)
    : total_(total), already_(already), enabled_(enabled), start_(std::chrono::steady_clock::now()),
      last_(start_) {
  draw(true);
}

void Progress::tick() {
  std::lock_guard lock(mutex_);
  ++done_;
  draw(done_ + already_ == total_);
}

void Progress::draw(bool force) {
  if (!enabled_) return;
  const auto t = std::chrono::steady_clock::now();
  if (!force && t - last_ < std::chrono::milliseconds(250)) return;
  last_ = t;
  const double s = std::chrono::duration<double>(t - start_).count();
  const double rate = s > 0 ? static_cast<double>(done_) / s : 0.0;
  const std::size_t all_done = done_ + already_;
  std::fprintf(stderr, "\r  %zu/%zu points (%.1f %%)", all_done, total_,
               total_ ? 100.0 * static_cast<double>(all_done) / static_cast<double>(total_)
                      : 100.0);
  if (done_ > 0) {
    const double left = static_cast<double>(total_ - all_done) / rate;
    const long l = static_cast<long>(left + 0.5);
    std::fprintf(stderr, ", %.3g points/s, %ld:%02ld:%02ld left   ", rate, l / 3600, (l / 60) % 60,
                 l % 60);
  }
  std::fflush(stderr);
}

void Progress::finish() {
  std::lock_guard lock(mutex_);
  if (enabled_) std::fprintf(stderr, "\r%70s\r", "");
}

} // namespace coulomb2d::sweep
