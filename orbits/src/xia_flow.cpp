// Xia's models (Eqs. 25-27) with their variational equations: Radau IIA steps in t, the
// Jacobian of Eq. (27) from XiaSystem::jacobian (the analytic d F_r / d(F_in, v) of
// xia_model.hpp), the step derivatives by internal differentiation (radau_iia.hpp). The flow is
// smooth wherever F_r is (the weights sech(alpha v) make it continuous at v = 0); its Jacobian
// jumps where |F_in| crosses mu_s (the clamp of the stick resultant, Eqs. 21-22 read
// consistently), a set the flow crosses transversally.
#include <Eigen/Dense>
#include <cmath>

#include "coulomb2d/exact_model.hpp"
#include "coulomb2d/xia_model.hpp"
#include "flows.hpp"
#include "radau_iia.hpp"

namespace coulomb2d::orbits::detail {

namespace {

using Vec4 = Eigen::Matrix<double, 4, 1>;
using M4 = Eigen::Matrix<double, 4, 4>;

struct XiaT {
  const XiaSystem* system;
  double rtol, atol;
  void f(double t, const Vec4& y, Vec4& dy) const {
    const State s{y[0], y[1], y[2], y[3]};
    State ds;
    (*system)(s, ds, t);
    dy << ds[0], ds[1], ds[2], ds[3];
  }
  void jac_exact(double t, const Vec4& y, M4& J) const {
    const State s{y[0], y[1], y[2], y[3]};
    double a[4][4], dfdt[4];
    system->jacobian(s, t, a, dfdt);
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) J(i, j) = a[i][j];
  }
  void jac(double t, const Vec4& y, double, const Vec4&, M4& J) const { jac_exact(t, y, J); }
  Vec4 weights(const Vec4& y0, const Vec4& y1) const {
    Vec4 w;
    for (int i = 0; i < 4; ++i)
      w[i] = 1.0 / (atol + rtol * std::max(std::abs(y0[i]), std::abs(y1[i])));
    return w;
  }
};

} // namespace

PeriodMapResult xia_flow(const Scene& scene, double t0, const State& s, double duration,
                         const FlowTolerances& tol) {
  PeriodMapResult res;
  res.solver = std::string("orbits/") + std::string(to_string(scene.run.model));
  const XiaSystem system(scene);
  // the tolerance transformation of the solver's Radau5 (radau5.hpp): a global error ~ rtol
  const double rtol = 0.2 * std::pow(tol.rtol, 0.8), atol = rtol * tol.atol / tol.rtol;
  const XiaT sys{&system, rtol, atol};
  RadauCounters counters;
  RadauIIA<4, XiaT> radau(sys, rtol, counters);
  Vec4 x;
  x << s[0], s[1], s[2], s[3];
  M4 Y = M4::Identity();
  const double t_end = t0 + duration;
  double t = t0;
  double h = exact::output_step(scene) / 16.0;
  while (t < t_end) {
    if (counters.steps + counters.rejected > 20'000'000) {
      res.message = "step budget exceeded at t = " + std::to_string(t);
      break;
    }
    bool to_end = false;
    double hs = h;
    if (t + hs >= t_end) {
      hs = t_end - t;
      to_end = true;
    }
    Vec4 x1;
    M4 D;
    const auto r = radau.try_step(t, x, hs, x1, tol.jacobian ? &D : nullptr);
    if (!r.accepted) {
      h = r.h_next;
      if (!(h > 1e-14 * std::max(1.0, std::abs(t)))) {
        res.message = "step size underflow at t = " + std::to_string(t);
        break;
      }
      continue;
    }
    x = x1;
    if (tol.jacobian) Y = D * Y;
    t = to_end ? t_end : t + hs;
    h = r.h_next;
  }
  res.ok = res.message.empty() && x.allFinite();
  if (!x.allFinite() && res.message.empty()) res.message = "non-finite state";
  for (int i = 0; i < 4; ++i) {
    res.state[i] = x[i];
    for (int j = 0; j < 4; ++j) res.jacobian[i][j] = Y(i, j);
  }
  res.reason = "the regularised flow is smooth (the Jacobian only jumps where |F_in| crosses mu_s)";
  res.stats.rhs_calls = counters.rhs_calls;
  res.stats.steps = counters.steps;
  res.stats.rejected = counters.rejected;
  res.stats.time_integrated = duration;
  return res;
}

} // namespace coulomb2d::orbits::detail
