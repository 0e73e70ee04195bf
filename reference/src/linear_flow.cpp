// The closed-form flow of x'' + xi x' + x = beta cos(Omega tau + theta) - mu_k sigma.
#include "coulomb2d/reference/linear_flow.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "roots.hpp"

namespace coulomb2d::reference {

double wrap_2pi(double a) {
  constexpr double two_pi = 2.0 * 3.14159265358979323846;
  double w = std::fmod(a, two_pi);
  if (w < 0.0) w += two_pi;
  return w >= two_pi ? 0.0 : w;
}

Mat2 transition_matrix(double xi, double tau) {
  // Phi = e^{-zeta tau} [[c + zeta s, s], [-s, c - zeta s]], with (d = zeta^2 - 1):
  //   d < 0: c = cos(w tau), s = sin(w tau)/w, w = sqrt(-d);
  //   d > 0: c = cosh(k tau), s = sinh(k tau)/k, k = sqrt(d) (the exponentials combined with
  //          e^{-zeta tau} so that nothing overflows);
  //   |d| tau^2 small: c = sum u^n/(2n)!, s = tau sum u^n/(2n+1)!, u = d tau^2 (exact at d = 0).
  const double zeta = 0.5 * xi;
  const double d = (zeta - 1.0) * (zeta + 1.0);
  const double u = d * tau * tau;
  double ec = 0.0; // e^{-zeta tau} c
  double es = 0.0; // e^{-zeta tau} s
  if (std::abs(u) < 1e-2) {
    double c = 0.0, s = 0.0, term_c = 1.0, term_s = 1.0;
    for (int n = 0; n < 8; ++n) {
      c += term_c;
      s += term_s;
      term_c *= u / ((2.0 * n + 1.0) * (2.0 * n + 2.0));
      term_s *= u / ((2.0 * n + 2.0) * (2.0 * n + 3.0));
    }
    const double e = std::exp(-zeta * tau);
    ec = e * c;
    es = e * s * tau;
  } else if (d < 0.0) {
    const double w = std::sqrt(-d);
    const double e = std::exp(-zeta * tau);
    ec = e * std::cos(w * tau);
    es = e * std::sin(w * tau) / w;
  } else {
    const double k = std::sqrt(d);
    const double slow = std::exp(-tau / (zeta + k)); // e^{(k - zeta) tau}, k - zeta = -1/(zeta + k)
    const double fast = std::exp(-(zeta + k) * tau);
    ec = 0.5 * (slow + fast);
    es = 0.5 * (slow - fast) / k;
  }
  return {ec + zeta * es, es, -es, ec - zeta * es};
}

Response linear_response(double Omega, double xi) {
  // g = 1/sqrt((1 - Omega^2)^2 + (xi Omega)^2), delta = atan2(xi Omega, 1 - Omega^2)
  const double re = (1.0 - Omega) * (1.0 + Omega);
  const double im = xi * Omega;
  return {1.0 / std::hypot(re, im), std::atan2(im, re)};
}

Slide::Slide(double beta, double Omega, double xi, double mu_k, double sigma, double theta,
             State1 y0)
    : beta_(beta), Omega_(Omega), xi_(xi), mu_k_(mu_k), sigma_(sigma), theta_(theta), y0_(y0) {
  const Response r = linear_response(Omega, xi);
  resonant_ = !std::isfinite(r.gain);
  P_ = resonant_ ? 0.0 : beta * r.gain;
  delta_ = r.lag;
  const State1 p0 = particular(0.0);
  d0_ = {y0[0] - p0[0], y0[1] - p0[1]};
}

State1 Slide::particular(double tau) const {
  if (resonant_) {
    // xi = 0, Omega = 1: x_p = (beta tau/2) sin(tau + theta) - mu_k sigma
    const double ph = tau + theta_;
    return {0.5 * beta_ * tau * std::sin(ph) - mu_k_ * sigma_,
            0.5 * beta_ * (std::sin(ph) + tau * std::cos(ph))};
  }
  // x_p = P cos(Omega tau + theta - delta) - mu_k sigma
  const double ph = Omega_ * tau + theta_ - delta_;
  return {P_ * std::cos(ph) - mu_k_ * sigma_, -P_ * Omega_ * std::sin(ph)};
}

State1 Slide::state(double tau) const {
  if (tau == 0.0) return y0_;
  const Mat2 phi = transition_matrix(xi_, tau);
  const State1 p = particular(tau);
  return {p[0] + phi[0] * d0_[0] + phi[1] * d0_[1], p[1] + phi[2] * d0_[0] + phi[3] * d0_[1]};
}

double Slide::input_force(double tau) const {
  const State1 y = state(tau);
  return beta_ * std::cos(Omega_ * tau + theta_) - xi_ * y[1] - y[0];
}

double Slide::acceleration(double tau) const {
  return input_force(tau) - mu_k_ * sigma_;
}

double Slide::jerk(double tau) const {
  const State1 y = state(tau);
  const double a = beta_ * std::cos(Omega_ * tau + theta_) - mu_k_ * sigma_ - xi_ * y[1] - y[0];
  return -beta_ * Omega_ * std::sin(Omega_ * tau + theta_) - xi_ * a - y[1];
}

namespace {

int automatic_samples(double Omega, double tau_end) {
  const double cycles = tau_end * std::max(1.0, Omega) / (2.0 * std::numbers::pi);
  return 64 + static_cast<int>(std::ceil(128.0 * std::min(cycles, 1e4)));
}

// The local minimum of x' in [lo, hi] where x'' rises through zero (a(lo) < 0 < a(hi)).
double velocity_minimum(const Slide& slide, double lo, double hi, double alo, double ahi) {
  const double tm =
      detail::bracketed_root([&](double t) { return slide.acceleration(t); }, lo, hi, alo, ahi);
  return slide.state(tm)[1];
}

// Whether x' > 0 just after a start at rest: x' ~ x''(0) tau + x'''(0) tau^2/2. x''(0) is treated
// as 0 within round-off of its terms (64 ulp of beta + |x0| + mu_k): at a breakaway with
// mu_s = mu_k it is exactly 0 in exact arithmetic, and the rate of the force decides.
bool starts_forward(const Slide& slide, double scale) {
  const double a0 = slide.acceleration(0.0);
  if (std::abs(a0) > 64.0 * std::numeric_limits<double>::epsilon() * scale) return a0 > 0.0;
  return slide.jerk(0.0) > 0.0;
}

} // namespace

double Slide::scale() const {
  return std::abs(beta_) + std::abs(y0_[0]) + std::abs(mu_k_);
}

bool velocity_positive(const Slide& slide, double tau_end, int samples) {
  if (!starts_forward(slide, slide.scale())) return false;
  const int n = samples > 0 ? samples : automatic_samples(slide.Omega(), tau_end);
  // x'' >= 0 at the start (up to round-off): no minimum of x' in the first interval from there.
  double t_prev = 0.0, a_prev = std::max(0.0, slide.acceleration(0.0));
  for (int i = 1; i <= n; ++i) {
    const double t = tau_end * i / n;
    const double a = slide.acceleration(t);
    if (i < n && slide.state(t)[1] < 0.0) return false;
    if (a_prev < 0.0 && a > 0.0 && velocity_minimum(slide, t_prev, t, a_prev, a) < 0.0)
      return false;
    t_prev = t;
    a_prev = a;
  }
  return true;
}

double first_velocity_zero(const Slide& slide, double tau_max, int samples) {
  const int n = samples > 0 ? samples : automatic_samples(slide.Omega(), tau_max);
  const auto v = [&](double t) { return slide.state(t)[1]; };
  const auto a = [&](double t) { return slide.acceleration(t); };
  if (!starts_forward(slide, slide.scale())) return 0.0; // never moves forward
  double t_prev = 0.0, a_prev = std::max(0.0, a(0.0)), v_prev = 0.0;
  for (int i = 1; i <= n; ++i) {
    const double t = tau_max * i / n;
    const double vt = v(t);
    const double at = a(t);
    double hi = t, vhi = vt;
    // A local minimum of x' inside (t_prev, t) may already be below zero.
    if (a_prev < 0.0 && at > 0.0) {
      const double tm = detail::bracketed_root(a, t_prev, t, a_prev, at);
      if (v(tm) <= 0.0) {
        hi = tm;
        vhi = v(tm);
      }
    }
    if (vhi <= 0.0) {
      double lo = t_prev, vlo = v_prev;
      if (i == 1) { // x'(0) = 0: move the lower end to where x' > 0 (x' ~ x''(0) tau there)
        lo = hi;
        for (int k = 0; k < 80 && !(vlo > 0.0); ++k) {
          lo *= 0.5;
          vlo = v(lo);
        }
        if (!(vlo > 0.0)) return 0.0;
      }
      return detail::bracketed_root(v, lo, hi, vlo, vhi);
    }
    t_prev = t;
    a_prev = at;
    v_prev = vt;
  }
  return -1.0;
}

} // namespace coulomb2d::reference
