#pragma once
// An independent reference for whole 2-D stick-slip orbits of the exact isotropic Coulomb law
// (docs/physics.md, "The exact isotropic Coulomb law"): a second implementation that shares no code
// with the project's solvers. It reads a coulomb2d::Scene as plain data (the system coefficients,
// the harmonic terms of each axis, the start state) and calls no solver function: its own forcing
// sums, its own integrator (GSL's implicit Bulirsch-Stoer stepper bsimp, Bader-Deuflhard, with
// an analytic Jacobian), its own stop, stick and breakaway logic, its own event location
// (Illinois regula falsi on re-integrated single steps: GSL's steppers have no dense output).
// tests/independent/no_shared_code.py (ctest independent.NoSharedCode) checks with nm that the
// library defines and uses no symbol of the solver library, and that its sources include no
// solver header and use none of the solver's inline helpers.
//
// The method (unlike the event solver's slides in t with an approach phase):
//  - A slide is integrated as a whole in the Sundman time sigma, dt = |v| dsigma, with the
//    velocity in polar form v = s (cos theta, sin theta), l = ln s, relative to the point where
//    the slide began (local time tau = t - t0, displacement q - q0). With F_in = F(t) - q - Xi v
//    (Eq. 23), e = v/s, e_perp = (-sin theta, cos theta), the law F_mu = mu_k e gives
//        dtau/dsigma = s, dq/dsigma = s^2 e, dl/dsigma = F_in.e - mu_k, dtheta/dsigma =
//        F_in.e_perp.
//    These are smooth at every speed: the direction's relaxation towards F_in, of rate |F_in|/s
//    in t (singular at a stop), has the rate |F_in| in sigma; a stop (turning or straight
//    alike) is l -> -infinity at the rate R = mu_k - F_in.e > 0, approached exponentially in
//    sigma; a sharp turn at a small speed is a smooth minimum of l. No sign change, root or
//    extrapolation is needed to reach a stop. (slide.hpp: the precision of F_in.e - mu_k where
//    it is small.)
//  - The stop is declared once s < 1e-30; the rest of the approach is the tail integral
//    dt = s dsigma with s ~ exp(-R sigma): t* = t + s/R, q* = q + s^2 e/(2R), in error by less
//    than 2 s |F_in|/R^2 (R changes along the tail by at most 2 |F_in| through the direction, and
//    by O(s) through t and q): far below round-off.
//  - A slide from rest (a breakaway, a reversal) starts along F_in/|F_in| (the law at v = 0) from
//    a seed tau = 1e-6/max(1, Omega_max) later, from the speed's Taylor series to tau^3
//    (integrate.cpp, Run::seed), in error by O(tau^3) in time: <= 1e-18.
//  - At a stop the mass sticks when |F_in| <= mu_s (F_in = F(t*) - q*), else it reverses along
//    F_in (a zero-duration stop); |F_in| = mu_s to round-off counts as a reversal only when
//    |F_in| is increasing.
//  - A stuck mass breaks away at the first upcrossing of g(t) = |F(t) - q|^2 - mu_s^2 above
//    64 eps mu_s^2 (breakaway.hpp: a bound on g'' makes sure no excursion is missed), located by
//    bisection to adjacent doubles.
//  - The error estimate is the distance to a companion run at rtol/10 (Options::estimate_error).
#include <array>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "coulomb2d/scene.hpp"

namespace coulomb2d::independent {

inline constexpr double not_a_number = std::numeric_limits<double>::quiet_NaN();

struct Options {
  /// Local error tolerance of every step, absolute on tau, l = ln|v|, theta and (scaled by
  /// max(1, the scene's force and start scale)) on x, y.
  double rtol = 1e-11;
  /// Dense samples and extremes are taken over [window_begin, t_end].
  double window_begin = 0.0;
  /// Dense samples: this many evenly spaced times over the window, both ends included (0: none;
  /// 1: t_end only).
  int samples = 0;
  /// Also run at rtol/10 and report the distance (error_estimate); false: error_estimate NaN.
  bool estimate_error = true;
};

enum class EventKind { stop, breakaway, reversal };

struct Event {
  EventKind kind = EventKind::stop;
  double t = 0.0;
  double x = 0.0, y = 0.0;
};

/// A maximal interval of positive length with v == 0 (one still running at t_end ends there; one
/// from the start at rest begins at 0).
struct StickInterval {
  double begin = 0.0;
  double end = 0.0;
  double x = 0.0, y = 0.0;
};

struct Point {
  double t = 0.0;
  std::array<double, 4> state{}; ///< x, y, x', y'
};

/// The distances to the companion run at rtol/10 (NaN when not estimated): an estimate of the
/// errors of this run. events_match is false when the two runs disagree on the number or kinds
/// of events (then event_time is infinite).
struct ErrorEstimate {
  double final_state = not_a_number;    ///< max over x, y, x', y' at t_end
  double event_time = not_a_number;     ///< max over all events, paired in order
  double event_position = not_a_number; ///< max over all events of |x|, |y| differences
  double amplitude = not_a_number;      ///< max of the max_abs_x, max_abs_y differences
  double samples = not_a_number;        ///< max over the dense samples' states
  bool events_match = true;
};

struct Stats {
  std::int64_t slides = 0;
  std::int64_t steps = 0;    ///< accepted steps in sigma
  std::int64_t rejected = 0; ///< rejected steps (error control or the turning cap)
  std::int64_t rhs_calls = 0;
};

struct Orbit {
  bool ok = false;
  std::string message; ///< why not ok
  double t_end = 0.0;
  std::array<double, 4> final_state{};
  std::vector<Event> events;                  ///< in time order (a breakaway at t = 0 included)
  std::vector<StickInterval> stick_intervals; ///< of the whole run
  std::vector<double> reversals;              ///< zero-duration stop times
  double max_abs_x = 0.0; ///< over the window, at the zeros of x' and the window ends
  double max_abs_y = 0.0;
  std::vector<Point> samples; ///< dense samples of the window
  ErrorEstimate error_estimate;
  Stats stats;
};

/// The exact law's orbit of the scene from its start state (Scene::start at t = 0) to t_end.
/// Harmonic forcing only (a series gives ok = false). Scene::run is ignored.
Orbit integrate(const Scene&, double t_end, const Options& = {});

} // namespace coulomb2d::independent
