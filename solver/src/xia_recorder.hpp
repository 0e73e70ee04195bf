#pragma once
// C++17-clean: included by xia_rosenbrock.cpp, compiled as C++17 (see solver/CMakeLists.txt).
// Shared by the Xia integrators (xia_solve.cpp, xia_rosenbrock.cpp): turns accepted steps into
// samples, counts, and decides when a run must stop. Internal to solver/src.
#include <algorithm>
#include <cmath>

#include <string>

#include "coulomb2d/exact_model.hpp"
#include "coulomb2d/solve.hpp"
#include "coulomb2d/xia_model.hpp"

namespace coulomb2d::detail {

class XiaRecorder {
public:
  XiaRecorder(const Scene& scene, const SolveOptions& options, std::string solver)
      : system(scene), t_end(run_duration(scene)), max_steps(scene.run.max_steps),
        options_(options) {
    solution.solver = std::move(solver);
    solution.t_begin = std::max(0.0, std::min(options.record_from, t_end));
    // Largest step: 1/16 of the shortest forcing or natural period keeps the quintic Hermite
    // dense output (trajectory.hpp) far below the integration tolerance (a series counts by
    // its mean spacing, exact::sampling_frequency; the steps stop at its sample times anyway).
    max_dt = 2.0 * 3.14159265358979323846 /
             (16.0 * std::max(1.0, exact::sampling_frequency(scene.forcing)));
  }

  /// Records an accepted state; false (and a status) when the run must stop.
  bool accept(double t, const State& s) {
    if (!std::all_of(s.begin(), s.end(), [](double v) { return std::isfinite(v); })) {
      fail(Status::non_finite, "the state became non-finite at t = " + std::to_string(t));
      return false;
    }
    solution.t_end = t;
    if (options_.sink) options_.sink(sample(t, s)); // every accepted step, from t = 0
    if (t >= solution.t_begin) {
      if (solution.samples.empty() && t > solution.t_begin && have_last_)
        solution.samples.push_back(sample(last_t_, last_));
      solution.samples.push_back(sample(t, s));
    }
    last_t_ = t;
    last_ = s;
    have_last_ = true;
    if (options_.progress && (++since_progress_ % 2000) == 0 && t_end > 0)
      options_.progress(t / t_end);
    return true;
  }

  bool over_budget() {
    if (solution.stats.steps < max_steps) return false;
    fail(Status::step_budget, "step budget run.max_steps = " + std::to_string(max_steps) +
                                  " exhausted at t = " + std::to_string(last_t_));
    return true;
  }

  /// The solution, its recorded range starting at its first sample.
  Solution finish() {
    if (!solution.samples.empty()) solution.t_begin = solution.samples.front().t;
    solution.final_state = last_;
    return std::move(solution);
  }

  void fail(Status s, std::string why) {
    solution.status = s;
    solution.message = std::move(why);
  }

  XiaSystem system;
  Solution solution;
  double t_end;
  double max_dt;
  long long max_steps;

private:
  Sample sample(double t, const State& s) const {
    const XiaForces f = system.forces(t, s);
    Sample x;
    x.t = t;
    x.state = s;
    x.accel = f.F_r;
    x.friction = f.friction;
    x.theta = f.theta ? *f.theta : std::nan("");
    x.mode = (f.stuck_branch || f.stick_eq30) ? Mode::stick : Mode::slip;
    return x;
  }

  const SolveOptions& options_;
  double last_t_ = 0.0;
  State last_{};
  bool have_last_ = false;
  long long since_progress_ = 0;
};

} // namespace coulomb2d::detail
