#pragma once
// The trajectory on a uniform grid t = k H (`coulomb2d run --sample-dt H`), from the samples a
// solver streams (SolveOptions::sink): each grid time inside the interval between two samples is
// the quintic Hermite dense output of that interval (trajectory.hpp), which never crosses a switch
// (two samples with the same t); the forces there are the model's at that state (the exact law:
// mu_k v/|v| sliding, the static friction F_in stuck; Xia's model: XiaSystem::forces). Each switch
// gives two extra rows, its samples before and after, marked as events. A sample at a grid time
// is that grid row itself.
#include <cstdint>
#include <functional>
#include <optional>

#include "coulomb2d/scene.hpp"
#include "coulomb2d/solution.hpp"
#include "coulomb2d/solve.hpp"
#include "coulomb2d/xia_model.hpp"

namespace coulomb2d {

class UniformResampler {
public:
  /// out(sample, event): a grid row (event false) or a switch's row (event true), in time order.
  using Output = std::function<void(const Sample&, bool event)>;
  /// H > 0 (the grid t = 0, H, 2H, ...); the scene must outlive the resampler.
  UniformResampler(const Scene& scene, double H, Output out);
  /// The next solver sample (use sink() as SolveOptions::sink).
  void add(const Sample& s);
  SampleSink sink();
  std::int64_t grid_rows() const { return grid_rows_; }
  std::int64_t event_rows() const { return event_rows_; }

private:
  Sample at(const Sample& a, const Sample& b, double t) const;
  const Scene& scene_;
  double H_;
  Output out_;
  std::optional<XiaSystem> xia_; // Xia's models: their forces at the interpolated state
  std::optional<Sample> prev_;
  bool prev_is_event_ = false; // prev_ was written as the 'after' row of a switch
  double next_k_ = 0.0;        // the index of the next grid time
  std::int64_t grid_rows_ = 0, event_rows_ = 0;
};

} // namespace coulomb2d
