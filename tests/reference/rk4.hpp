#pragma once
// A self-written classical RK4 for the 1-D oscillator on one slide (friction sign fixed):
//   x'' = beta cos(Omega t + theta) - mu sigma - xi x' - x,
// independent of the closed forms under test. Its global error is O(dt^4); the tests estimate it
// by Richardson: err(dt) ~ |y(dt) - y(dt/2)| * 16/15.
#include <array>
#include <cmath>
#include <functional>

namespace coulomb2d::reference::test {

using Y = std::array<double, 2>;

struct Slide1d {
  double beta, Omega, xi, mu, sigma, theta;
  Y rhs(double t, const Y& y) const {
    return {y[1], beta * std::cos(Omega * t + theta) - mu * sigma - xi * y[1] - y[0]};
  }
  Y step(double t, const Y& y, double dt) const {
    const Y k1 = rhs(t, y);
    const Y k2 = rhs(t + 0.5 * dt, {y[0] + 0.5 * dt * k1[0], y[1] + 0.5 * dt * k1[1]});
    const Y k3 = rhs(t + 0.5 * dt, {y[0] + 0.5 * dt * k2[0], y[1] + 0.5 * dt * k2[1]});
    const Y k4 = rhs(t + dt, {y[0] + dt * k3[0], y[1] + dt * k3[1]});
    return {y[0] + dt / 6.0 * (k1[0] + 2.0 * k2[0] + 2.0 * k3[0] + k4[0]),
            y[1] + dt / 6.0 * (k1[1] + 2.0 * k2[1] + 2.0 * k3[1] + k4[1])};
  }
  /// n steps from (0, y0) to t_end; `observe(t, y)` after each step.
  Y integrate(Y y, double t_end, int n,
              const std::function<void(double, const Y&)>& observe = nullptr) const {
    const double dt = t_end / n;
    for (int i = 0; i < n; ++i) {
      y = step(i * dt, y, dt);
      if (observe) observe((i + 1) * dt, y);
    }
    return y;
  }
  /// From rest at t = 0, step dt until x' changes sign, then land on x' = 0 with Newton steps
  /// dt' = -x'/x'' (each an RK4 step). Returns {t_stop, x_stop}.
  std::array<double, 2> to_next_stop(Y y, double dt, double t_max) const {
    double t = 0.0;
    const double s = sigma;
    while (t < t_max) {
      const Y next = step(t, y, dt);
      if (next[1] * s <= 0.0 && t > 0.0) break;
      y = next;
      t += dt;
    }
    for (int k = 0; k < 4; ++k) {
      const double a = rhs(t, y)[1];
      const double d = -y[1] / a;
      y = step(t, y, d);
      t += d;
    }
    return {t, y[0]};
  }
};

/// |a - b| for states.
inline double distance(const Y& a, const Y& b) {
  return std::hypot(a[0] - b[0], a[1] - b[1]);
}

} // namespace coulomb2d::reference::test
