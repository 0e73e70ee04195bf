// Xia's model with odeint's stiff rosenbrock4 (order 4, L-stable) and the analytic Jacobian
// (XiaSystem::jacobian). Large alpha makes the sech transition stiff: this is the method for it.
#include <boost/numeric/odeint.hpp>

#include "xia_recorder.hpp"

namespace coulomb2d {

namespace odeint = boost::numeric::odeint;
using Vector = boost::numeric::ublas::vector<double>;
using Matrix = boost::numeric::ublas::matrix<double>;

Solution solve_xia_rosenbrock4(const Scene& scene, const SolveOptions& options) {
  detail::XiaRecorder rec(scene, options, std::string(to_string(scene.run.model)) + "/rosenbrock4");
  auto& stats = rec.solution.stats;
  const XiaSystem& xs = rec.system;
  auto rhs = [&](const Vector& x, Vector& dxdt, double t) {
    ++stats.rhs_calls;
    State s{x[0], x[1], x[2], x[3]}, d{};
    xs(s, d, t);
    for (int i = 0; i < 4; ++i) dxdt[i] = d[i];
  };
  auto jac = [&](const Vector& x, Matrix& J, double t, Vector& dfdt) {
    State s{x[0], x[1], x[2], x[3]};
    double Jm[4][4], df[4];
    xs.jacobian(s, t, Jm, df);
    for (int r = 0; r < 4; ++r) {
      for (int c = 0; c < 4; ++c) J(r, c) = Jm[r][c];
      dfdt[r] = df[r];
    }
  };
  odeint::rosenbrock4_controller<odeint::rosenbrock4<double>> stepper(effective_atol(scene.run),
                                                                      effective_rtol(scene.run));
  Vector x(4);
  for (int i = 0; i < 4; ++i) x[i] = scene.start[i];
  double t = 0.0, dt = std::min(1e-3, rec.max_dt);
  rec.accept(t, scene.start);
  while (t < rec.t_end) {
    if (rec.over_budget()) break;
    // Never step across the end or a breakpoint of the forcing (a series' sample time).
    dt = std::min({dt, rec.max_dt, rec.t_end - t,
                   scene.forcing.next_breakpoint(t + 1e-12 * std::max(1.0, t)) - t});
    const double t_before = t;
    if (stepper.try_step(std::make_pair(rhs, jac), x, t, dt) == odeint::fail) {
      ++stats.rejected;
      if (dt < 1e-14 * std::max(1.0, std::abs(t))) {
        rec.fail(Status::step_underflow,
                 "rosenbrock4 step size fell below 1e-14 at t = " + std::to_string(t));
        break;
      }
      continue;
    }
    ++stats.steps;
    if (rec.t_end - t < 1e-12 * std::max(1.0, rec.t_end) && t != t_before) t = rec.t_end;
    if (!rec.accept(t, State{x[0], x[1], x[2], x[3]})) break;
  }
  return rec.finish();
}

} // namespace coulomb2d
