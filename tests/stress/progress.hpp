#pragma once
// Progress of a long grid on stdout, flushed (ctest shows it with --output-on-failure or -V, and
// the log keeps it): "[i/n] elapsed 12.3 s, remaining ~45 s: what".
#include <chrono>
#include <cstdio>
#include <string>

namespace coulomb2d::stress {

class Progress {
public:
  explicit Progress(int total) : total_(total), start_(std::chrono::steady_clock::now()) {}
  /// Before case i (1-based): prints the count, the elapsed time and an estimate of the rest
  /// (the mean time per case so far times the cases left).
  void next(const std::string& what) {
    ++done_;
    const double elapsed = seconds();
    std::printf("[%d/%d] elapsed %.1f s", done_, total_, elapsed);
    if (done_ > 1) std::printf(", remaining ~%.0f s", elapsed / (done_ - 1) * (total_ - done_ + 1));
    std::printf(": %s\n", what.c_str());
    std::fflush(stdout);
  }
  double seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

private:
  int total_;
  int done_ = 0;
  std::chrono::steady_clock::time_point start_;
};

} // namespace coulomb2d::stress
