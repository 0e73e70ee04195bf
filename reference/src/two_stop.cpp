// The symmetric two-stop orbit by piecewise-analytic shooting.
#include "coulomb2d/reference/two_stop.hpp"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_multiroots.h>
#include <gsl/gsl_vector.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "coulomb2d/reference/linear_flow.hpp"
#include "scaling.hpp"

namespace coulomb2d::reference {

namespace {
constexpr double pi = std::numbers::pi;
constexpr double nan = std::numeric_limits<double>::quiet_NaN();

Slide forward_slide(const OscillatorParameters& p, double Z, double theta_b) {
  return Slide(p.beta, p.Omega, p.xi, p.mu_k, 1.0, theta_b, {-Z, 0.0});
}

// The residuals of (1)-(3), unknowns u = (Z, theta_b, tau_s).
int residuals(const gsl_vector* u, void* params, gsl_vector* f) {
  const auto& p = *static_cast<const OscillatorParameters*>(params);
  const double Z = gsl_vector_get(u, 0), theta = gsl_vector_get(u, 1), tau = gsl_vector_get(u, 2);
  const State1 y = forward_slide(p, Z, theta).state(tau);
  gsl_vector_set(f, 0, p.beta * std::cos(theta) + Z - p.mu_s); // (1) breakaway from -Z
  gsl_vector_set(f, 1, y[0] - Z);                              // (2) stops at +Z
  gsl_vector_set(f, 2, y[1]);                                  // (3) ... at rest
  for (int i = 0; i < 3; ++i)
    if (!std::isfinite(gsl_vector_get(f, static_cast<std::size_t>(i)))) return GSL_EBADFUNC;
  return GSL_SUCCESS;
}

struct Candidate {
  double Z, theta, tau;
};

// GSL hybrids from the guess; nullopt-like flag when it does not converge to 1e-12.
bool solve_system(const OscillatorParameters& p, Candidate& c) {
  gsl_error_handler_t* old = gsl_set_error_handler_off();
  OscillatorParameters params = p;
  gsl_multiroot_function fn{&residuals, 3, &params};
  gsl_vector* u = gsl_vector_alloc(3);
  gsl_vector_set(u, 0, c.Z);
  gsl_vector_set(u, 1, c.theta);
  gsl_vector_set(u, 2, c.tau);
  gsl_multiroot_fsolver* s = gsl_multiroot_fsolver_alloc(gsl_multiroot_fsolver_hybrids, 3);
  bool ok = gsl_multiroot_fsolver_set(s, &fn, u) == GSL_SUCCESS;
  const double scale = 1.0 + p.beta + p.mu_s;
  for (int it = 0; ok && it < 200; ++it) {
    if (gsl_multiroot_test_residual(s->f, 1e-15 * scale) == GSL_SUCCESS) break;
    if (gsl_multiroot_fsolver_iterate(s) != GSL_SUCCESS) break;
  }
  ok = ok && gsl_multiroot_test_residual(s->f, 1e-12 * scale) == GSL_SUCCESS;
  c = {gsl_vector_get(s->x, 0), gsl_vector_get(s->x, 1), gsl_vector_get(s->x, 2)};
  gsl_multiroot_fsolver_free(s);
  gsl_vector_free(u);
  gsl_set_error_handler(old);
  return ok;
}

// Admissibility; an empty string when admissible.
std::string check(const OscillatorParameters& p, const Candidate& c) {
  const double h = pi / p.Omega;
  if (!(c.Z > 0.0)) return "stick position Z <= 0";
  if (!(c.tau > 0.0 && c.tau < h)) return "slide time not in (0, T/2): no stick lasts";
  if (!velocity_positive(forward_slide(p, c.Z, c.theta), c.tau))
    return "the slide velocity changes sign";
  // Stick at +Z over the phases [theta_e, theta_b + pi]: F_in = beta cos(theta) - Z is monotone
  // between multiples of pi, so its extremes are at the ends and at k pi inside.
  const auto F = [&](double th) { return p.beta * std::cos(th) - c.Z; };
  const double theta_e = c.theta + p.Omega * c.tau, theta_end = c.theta + pi;
  if (std::abs(F(theta_e)) > p.mu_s) return "the stop is not a stick (|F_in| > mu_s at the stop)";
  for (double k = std::floor(theta_e / pi) + 1.0; k * pi < theta_end; k += 1.0)
    if (std::abs(F(k * pi)) >= p.mu_s) return "the stick does not last (an earlier breakaway)";
  return {};
}

} // namespace

namespace {

// The orbit at forces of order one (two_stop scales).
TwoStop two_stop_unit(const OscillatorParameters& p) {
  TwoStop r{false, nan, nan, nan, nan, "no slide from a breakaway at -Z stops at +Z"};
  const double h = pi / p.Omega;
  // Scan theta_b: Z from (1), the slide to its first stop (searched up to a whole period so that
  // the residual stays continuous near tau_s = T/2), residual x(tau_s) - Z.
  constexpr int m = 360;
  struct Sample {
    bool valid;
    double theta, Z, tau, R;
  };
  std::vector<Sample> scan(m + 1);
  for (int i = 0; i <= m; ++i) {
    Sample& s = scan[static_cast<std::size_t>(i)];
    s.theta = 2.0 * pi * i / m;
    s.Z = p.mu_s - p.beta * std::cos(s.theta);
    s.valid = false;
    if (!(s.Z > 0.0)) continue;
    const Slide slide = forward_slide(p, s.Z, s.theta);
    s.tau = first_velocity_zero(slide, 2.0 * h);
    if (!(s.tau > 0.0)) continue;
    s.R = slide.state(s.tau)[0] - s.Z;
    s.valid = std::isfinite(s.R);
  }
  std::string last_reason = r.reason;
  for (int i = 0; i < m; ++i) {
    const Sample& a = scan[static_cast<std::size_t>(i)];
    const Sample& b = scan[static_cast<std::size_t>(i) + 1];
    if (!a.valid || !b.valid || (a.R > 0.0) == (b.R > 0.0)) continue;
    const double w = a.R / (a.R - b.R); // linear interpolation of the sign change
    Candidate c{a.Z + w * (b.Z - a.Z), a.theta + w * (b.theta - a.theta),
                a.tau + w * (b.tau - a.tau)};
    if (!solve_system(p, c)) {
      last_reason = "the multiroot solver did not converge";
      continue;
    }
    const std::string why = check(p, c);
    r.stick_position = c.Z;
    r.breakaway_phase = wrap_2pi(c.theta);
    r.slide_time = c.tau;
    r.stick_fraction = 1.0 - c.tau / h;
    if (why.empty()) {
      r.exists = true;
      r.reason = "ok";
      return r;
    }
    last_reason = why;
  }
  r.reason = last_reason;
  return r;
}

} // namespace

TwoStop two_stop(const OscillatorParameters& p) {
  if (const std::string bad = validate(p); !bad.empty()) return {false, nan, nan, nan, nan, bad};
  // Homogeneous in (beta, mu_k, mu_s) and Z (scaling.hpp): solved at forces of order one, where
  // the residual tolerances 1e-15 (1 + beta + mu_s) mean what they say, and Z scaled back exactly.
  const double s = detail::force_scale({p.beta, p.mu_k, p.mu_s});
  TwoStop r = two_stop_unit({p.beta / s, p.Omega, p.xi, p.mu_k / s, p.mu_s / s});
  r.stick_position *= s;
  return r;
}

std::array<double, 2> two_stop_state(const OscillatorParameters& p, const TwoStop& o, double t) {
  if (!std::isfinite(o.stick_position) || !std::isfinite(o.breakaway_phase)) return {nan, nan};
  const double h = pi / p.Omega;
  double s = std::fmod(t - o.breakaway_phase / p.Omega, 2.0 * h);
  if (s < 0.0) s += 2.0 * h;
  const Slide slide = forward_slide(p, o.stick_position, o.breakaway_phase);
  if (s < o.slide_time) return slide.state(s); // forward slide
  if (s < h) return {o.stick_position, 0.0};   // stuck at +Z
  if (s < h + o.slide_time) {                  // x(t + T/2) = -x(t)
    const auto y = slide.state(s - h);
    return {-y[0], -y[1]};
  }
  return {-o.stick_position, 0.0}; // stuck at -Z
}

} // namespace coulomb2d::reference
