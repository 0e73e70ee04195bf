// Xia's model integrated with Boost.Odeint: adaptive dopri5 and fixed-step rk4.
// (The stiff rosenbrock4 lives in xia_rosenbrock.cpp: one heavy template set per file.)
#include <boost/numeric/odeint.hpp>

#include "xia_recorder.hpp"

namespace coulomb2d {

namespace odeint = boost::numeric::odeint;

Solution solve_xia_rosenbrock4(const Scene& scene,
                               const SolveOptions& options); // xia_rosenbrock.cpp

namespace {

// The system with a counter of right-hand-side calls.
struct Counted {
  const XiaSystem* system;
  std::int64_t* calls;
  void operator()(const State& s, State& dsdt, double t) const {
    ++*calls;
    (*system)(s, dsdt, t);
  }
};

Solution solve_dopri5(const Scene& scene, const SolveOptions& options) {
  detail::XiaRecorder rec(scene, options, std::string(to_string(scene.run.model)) + "/dopri5");
  auto& stats = rec.solution.stats;
  Counted sys{&rec.system, &stats.rhs_calls};
  auto stepper = odeint::make_controlled(effective_atol(scene.run), effective_rtol(scene.run),
                                         odeint::runge_kutta_dopri5<State>());
  State s = scene.start;
  double t = 0.0;
  double dt = std::min(1e-3, rec.max_dt);
  rec.accept(t, s);
  while (t < rec.t_end) {
    if (rec.over_budget()) break;
    // Never step across the end or a breakpoint of the forcing (a series' sample time).
    dt = std::min({dt, rec.max_dt, rec.t_end - t,
                   scene.forcing.next_breakpoint(t + 1e-12 * std::max(1.0, t)) - t});
    const double t_before = t;
    if (stepper.try_step(sys, s, t, dt) == odeint::fail) {
      ++stats.rejected;
      if (dt < 1e-14 * std::max(1.0, std::abs(t))) {
        rec.fail(Status::step_underflow,
                 "dopri5 step size fell below 1e-14 at t = " + std::to_string(t));
        break;
      }
      continue;
    }
    ++stats.steps;
    // Land exactly on t_end despite round-off in t += dt.
    if (rec.t_end - t < 1e-12 * std::max(1.0, rec.t_end) && t != t_before) t = rec.t_end;
    if (!rec.accept(t, s)) break;
  }
  return rec.finish();
}

Solution solve_rk4(const Scene& scene, const SolveOptions& options) {
  detail::XiaRecorder rec(scene, options, std::string(to_string(scene.run.model)) + "/rk4");
  auto& stats = rec.solution.stats;
  Counted sys{&rec.system, &stats.rhs_calls};
  odeint::runge_kutta4<State> stepper;
  const double h = scene.run.dt;
  const auto n = static_cast<long long>(std::ceil(rec.t_end / h - 1e-9));
  State s = scene.start;
  rec.accept(0.0, s);
  for (long long k = 0; k < n; ++k) {
    if (rec.over_budget()) break;
    const double t = static_cast<double>(k) * h;
    const double step = std::min(h, rec.t_end - t);
    stepper.do_step(sys, s, t, step);
    ++stats.steps;
    if (!rec.accept(k + 1 == n ? rec.t_end : t + step, s)) break;
  }
  return rec.finish();
}

} // namespace

Solution solve_xia(const Scene& scene, const SolveOptions& options) {
  switch (effective_method(scene.run)) {
  case Method::rk4:
    return solve_rk4(scene, options);
  case Method::rosenbrock4:
    return solve_xia_rosenbrock4(scene, options);
  default:
    return solve_dopri5(scene, options);
  }
}

} // namespace coulomb2d
