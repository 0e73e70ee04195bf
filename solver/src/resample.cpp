// UniformResampler (resample.hpp).
#include "coulomb2d/resample.hpp"

#include <cmath>
#include <limits>

#include "coulomb2d/exact_model.hpp"
#include "coulomb2d/trajectory.hpp"

namespace coulomb2d {

UniformResampler::UniformResampler(const Scene& scene, double H, Output out)
    : scene_(scene), H_(H), out_(std::move(out)) {
  if (scene.run.model != Model::exact) xia_.emplace(scene);
}

SampleSink UniformResampler::sink() {
  return [this](const Sample& s) { add(s); };
}

Sample UniformResampler::at(const Sample& a, const Sample& b, double t) const {
  const State x = interpolate_in(a, b, t);
  if (xia_) {
    const XiaForces f = xia_->forces(t, x);
    Sample s;
    s.t = t;
    s.state = x;
    s.accel = f.F_r;
    s.friction = f.friction;
    s.theta = f.theta ? *f.theta : std::numeric_limits<double>::quiet_NaN();
    s.mode = (f.stuck_branch || f.stick_eq30) ? Mode::stick : Mode::slip;
    return s;
  }
  // The exact law: an interval between two samples lies in one mode (a switch is a pair of
  // samples with the same t); a stuck interval has v = 0, the stick position exactly (not its
  // interpolant, off by round-off) and friction F_in.
  if (a.mode == Mode::stick && b.mode == Mode::stick)
    return exact::Recorder::stick_sample(scene_, t, position(a.state));
  const Vec2 v = velocity(x);
  const double sp = norm(v);
  const Vec2 e = sp > 0.0 ? v / sp : exact::unit_or_zero(b.friction); // (the start of a slide)
  return exact::Recorder::slip_sample(scene_, t, x, e);
}

void UniformResampler::add(const Sample& b) {
  if (!prev_) { // the first sample (t = 0): the first grid row when it is on the grid
    if (b.t == 0.0) {
      out_(b, false);
      ++grid_rows_;
      next_k_ = 1.0;
    }
    prev_ = b;
    return;
  }
  const Sample a = *prev_;
  if (b.t == a.t) { // a switch: its two samples, marked
    if (!prev_is_event_) {
      out_(a, true);
      ++event_rows_;
    }
    out_(b, true);
    ++event_rows_;
    prev_ = b;
    prev_is_event_ = true;
    return;
  }
  // the grid times in (a.t, b.t]; one within 1e-9 H past b.t (round-off of k H at the run's end)
  // is the state at b.t
  for (double tk = next_k_ * H_; tk <= b.t + 1e-9 * H_; tk = ++next_k_ * H_) {
    if (tk <= a.t) continue;
    out_(tk >= b.t ? [&] {
      Sample s = b;
      s.t = tk;
      return s;
    }()
                   : at(a, b, tk),
         false);
    ++grid_rows_;
  }
  prev_ = b;
  prev_is_event_ = false;
}

} // namespace coulomb2d
