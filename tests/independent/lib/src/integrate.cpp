// The run of the independent reference: stick phases (breakaway.hpp), slides in the Sundman
// time (slide.hpp), the decisions at stops, the output of the window, and the error estimate
// from a companion run (reference.hpp describes the method).
#include <algorithm>
#include <cmath>
#include <limits>

#include <gsl/gsl_errno.h>

#include "breakaway.hpp"
#include "coulomb2d/independent/reference.hpp"
#include "harmonic_forcing.hpp"
#include "slide.hpp"

namespace coulomb2d::independent {

namespace {

using namespace detail;

constexpr double eps = std::numeric_limits<double>::epsilon();
constexpr double stop_speed = 1e-30;    // a turning stop: the speed falls below this
constexpr double straight_stop = 1e-12; // a straight stop: the speed, relative to the peak
constexpr double straight_angle = 1e-2; // ... while |sin| of the angle to the line is below
constexpr double seed_time = 1e-6;      // the seed of a slide from rest, in units of 1/Omega_max
constexpr std::int64_t event_budget = 1'000'000;
constexpr std::int64_t step_budget = 50'000'000;

// GSL's default error handler aborts; the run reports GSL's status codes instead.
struct QuietGsl {
  gsl_error_handler_t* old = gsl_set_error_handler_off();
  ~QuietGsl() { gsl_set_error_handler(old); }
};

class Run {
public:
  Run(const Scene& scene, double t_end, const Options& opt, double tol)
      : F_(scene.forcing), sys_(&F_, scene.system), mu_s_(scene.system.mu_s),
        mu_k_(scene.system.mu_k), t_end_(t_end), wb_(std::min(opt.window_begin, t_end)),
        start_(scene.start),
        slider_(sys_, tol,
                std::max(1.0, F_.bound(0) + std::hypot(scene.start[0], scene.start[1]) +
                                  std::hypot(scene.start[2], scene.start[3]))) {
    if (opt.samples == 1) out_.push_back(t_end);
    for (int k = 0; k < opt.samples && opt.samples > 1; ++k)
      out_.push_back(k + 1 == opt.samples
                         ? t_end
                         : wb_ + (t_end - wb_) * static_cast<double>(k) / (opt.samples - 1));
    o_.t_end = t_end;
  }

  Orbit run() {
    double t = 0.0;
    double qx = start_[0], qy = start_[1];
    const double vx = start_[2], vy = start_[3];
    bool stuck = false;
    SlideState u{};
    if (wb_ <= 0.0) extreme(qx, qy, 0.0);
    if (std::hypot(vx, vy) > 0.0) {
      const double s = std::hypot(vx, vy);
      sys_.set_base(0.0, qx, qy);
      u = {0.0, 0.0, 0.0, std::log(s), std::atan2(vy, vx)};
      h0_ = 1e-3 / s;
    } else if (reverses(0.0, qx, qy)) {
      if (!event(EventKind::breakaway, 0.0, qx, qy)) return std::move(o_);
      u = seed(0.0, qx, qy);
    } else {
      stuck = true;
    }
    while (t < t_end_) {
      if (stuck) {
        const auto tb = breakaway_time(F_, qx, qy, mu_s_, t, t_end_, sys_.calls);
        const double t1 = tb.value_or(t_end_);
        at_rest(t, t1, qx, qy);
        if (!tb) {
          t = t_end_;
          o_.final_state = {qx, qy, 0.0, 0.0};
          break;
        }
        t = *tb;
        if (!event(EventKind::breakaway, t, qx, qy)) return std::move(o_);
        u = seed(t, qx, qy);
        stuck = false;
        continue;
      }
      if (!slide(u, t, qx, qy)) return std::move(o_);
      if (t >= t_end_) break;
      // a stop at (t, q): stick, or a zero-duration stop (reversal) along F_in
      if (reverses(t, qx, qy)) {
        o_.reversals.push_back(t);
        if (!event(EventKind::reversal, t, qx, qy)) return std::move(o_);
        u = seed(t, qx, qy);
      } else {
        if (!event(EventKind::stop, t, qx, qy)) return std::move(o_);
        stuck = true;
      }
    }
    o_.ok = true;
    o_.stats.steps = slider_.steps();
    o_.stats.rejected = slider_.rejected();
    o_.stats.rhs_calls = sys_.calls;
    extreme(o_.final_state[0], o_.final_state[1], t_end_);
    return std::move(o_);
  }

private:
  // The law at v = 0: the mass moves when |F_in| = |F(t) - q| exceeds mu_s, or equals it to
  // round-off while rising.
  bool reverses(double t, double qx, double qy) const {
    const auto F = F_.value(t), dF = F_.rate(t);
    const double fx = F[0] - qx, fy = F[1] - qy, m = std::hypot(fx, fy);
    if (std::abs(m - mu_s_) <= 64.0 * eps * std::max(1.0, mu_s_))
      return fx * dF[0] + fy * dF[1] > 0.0;
    return m > mu_s_;
  }

  bool event(EventKind kind, double t, double x, double y) {
    o_.events.push_back({kind, t, x, y});
    if (static_cast<std::int64_t>(o_.events.size()) > event_budget) {
      o_.message = "more than " + std::to_string(event_budget) + " events";
      return false;
    }
    return true;
  }

  // The start of a slide from rest at (t0, q0) along e0 = F_in0/|F_in0| (the law at v = 0), tau
  // = seed_time/Omega_max later, from the speed's Taylor series G0 tau + a tau^2/2 + b tau^3/6:
  // with v = 0, v' = G0 e0, v'' = a e0 at tau = 0 and F_in' = F' - v - Xi v',
  //   G0 = |F_in0| - mu_k,  a = F'.e0 - G0 xe,  xe = (Xi e0).e0,
  //   b = F''.e0 - G0 - a xe + |(F' - G0 Xi e0)_perp|^2/|F_in0|
  // (d^2|F_in|/dt^2; the direction's lag behind F_in, psi = O(tau) for G0 > 0 and O(tau^2) for
  // G0 = 0, changes the speed by |F_in| psi^2/2: O(tau^3) resp. O(tau^5) in s). The neglected
  // terms are a time error of O(tau^3) (G0 > 0) or O(tau^3/a) (G0 = 0): <= 1e-18.
  SlideState seed(double t0, double qx, double qy) {
    sys_.set_base(t0, qx, qy);
    const auto dF = F_.rate(t0), ddF = F_.curvature(t0);
    const double m = sys_.m0, ex = sys_.Fin0[0] / m, ey = sys_.Fin0[1] / m;
    const double xe = sys_.xi_x * ex * ex + sys_.xi_y * ey * ey;
    const double G0 = std::max(0.0, m - mu_k_);
    const double a = dF[0] * ex + dF[1] * ey - G0 * xe;
    const double px = dF[0] - G0 * sys_.xi_x * ex, py = dF[1] - G0 * sys_.xi_y * ey;
    const double perp = -px * ey + py * ex;
    const double b = ddF[0] * ex + ddF[1] * ey - G0 - a * xe + perp * perp / m;
    seed_ = {G0, a, b};
    const double tau = seed_time / std::max(1.0, F_.max_frequency());
    const auto st = seeded(tau);
    h0_ = tau / std::max(std::exp(st[il]), 1e-300);
    return st;
  }
  // The seed's expansion at tau (relative to the base point): s and the distance along e0.
  SlideState seeded(double tau) const {
    const double G0 = seed_[0], a = seed_[1], b = seed_[2];
    const double s = std::max(tau * (G0 + tau * (a / 2.0 + tau * b / 6.0)), 1e-300);
    const double d = tau * tau * (G0 / 2.0 + tau * (a / 6.0 + tau * b / 24.0));
    return {tau, d * std::cos(sys_.theta0), d * std::sin(sys_.theta0), std::log(s), sys_.theta0};
  }

  std::array<double, 4> cartesian(const SlideState& u) const {
    const double s = std::exp(u[il]);
    return {sys_.x(u), sys_.y(u), s * std::cos(u[ith]), s * std::sin(u[ith])};
  }

  void sample(double t, const std::array<double, 4>& state) { o_.samples.push_back({t, state}); }

  void extreme(double x, double y, double t) {
    if (t < wb_) return;
    o_.max_abs_x = std::max(o_.max_abs_x, std::abs(x));
    o_.max_abs_y = std::max(o_.max_abs_y, std::abs(y));
  }

  // At rest at q on [t0, t1]: the stick interval, its samples and its extremes.
  void at_rest(double t0, double t1, double qx, double qy) {
    if (t1 > t0) o_.stick_intervals.push_back({t0, t1, qx, qy});
    while (next_ < out_.size() && out_[next_] <= t1) sample(out_[next_++], {qx, qy, 0.0, 0.0});
    if (t1 >= wb_) extreme(qx, qy, std::max(t0, wb_));
  }

  // The outputs of the last step up to t_limit: samples at their times, x and y at the zeros of
  // x' and y' (cos theta, sin theta), and the window's first point.
  void step_outputs(double t_limit) {
    const SlideState &a = slider_.previous(), &b = slider_.current();
    const double tol = 4.0 * eps * std::max(1.0, t_limit);
    const double ta = sys_.time(a), tb = sys_.time(b);
    SlideState u;
    while (next_ < out_.size() && out_[next_] <= std::min(tb, t_limit)) {
      const double tk = out_[next_++], rel = tk - sys_.t0;
      if (rel <= a[it]) { // (inside a slide's seed: the seed's expansion)
        sample(tk, cartesian(seeded(std::max(rel, 0.0))));
        continue;
      }
      slider_.locate([rel](const SlideState& w) { return w[it] - rel; }, tol, u);
      sample(tk, cartesian(u));
    }
    if (tb < wb_ || ta > t_limit) return;
    if (ta < wb_ && !window_started_) {
      const double rel = wb_ - sys_.t0;
      slider_.locate([rel](const SlideState& w) { return w[it] - rel; }, tol, u);
      extreme(sys_.x(u), sys_.y(u), wb_);
      window_started_ = true;
    }
    for (int axis = 0; axis < 2; ++axis) {
      const auto g = [axis](const SlideState& w) {
        return axis == 0 ? std::cos(w[ith]) : std::sin(w[ith]);
      };
      if (g(a) * g(b) < 0.0) {
        slider_.locate(g, 1e-15, u);
        if (sys_.time(u) <= t_limit) extreme(sys_.x(u), sys_.y(u), sys_.time(u));
      }
    }
    if (tb <= t_limit) extreme(sys_.x(b), sys_.y(b), tb);
  }

  // A slide from u (relative to the base point set by seed() or run()); returns at a stop (t, q
  // the stop) or at t_end (o_.final_state set).
  bool slide(const SlideState& u0, double& t, double& qx, double& qy) {
    ++o_.stats.slides;
    slider_.start(u0, h0_);
    const double rel_end = t_end_ - sys_.t0;
    double peak = std::exp(u0[il]);
    while (true) {
      if (!slider_.step()) {
        o_.message = slider_.message() + " at t = " + std::to_string(sys_.time(slider_.current()));
        return false;
      }
      if (slider_.steps() > step_budget) {
        o_.message = "step budget exceeded";
        return false;
      }
      const SlideState& b = slider_.current();
      if (b[it] >= rel_end) {
        SlideState u;
        slider_.locate([rel_end](const SlideState& w) { return w[it] - rel_end; },
                       4.0 * eps * t_end_, u);
        step_outputs(t_end_);
        o_.final_state = cartesian(u);
        t = t_end_;
        return true;
      }
      step_outputs(sys_.time(b));
      const double s = std::exp(b[il]);
      peak = std::max(peak, s);
      const auto Fin = sys_.F_in_at(b);
      const double c = std::cos(b[ith]), n = std::sin(b[ith]);
      const double Fe = Fin[0] * c + Fin[1] * n, Fp = -Fin[0] * n + Fin[1] * c;
      const double R = mu_k_ - Fe;
      // A turning stop: s < stop_speed while falling. A straight stop (v against F_in, as in
      // collinear motion): the direction's deviation phi from the line grows like s^(-|F_in|/R)
      // there (R = mu_k + |F_in|), so a round-off deviation would turn a collinear stop into a
      // sharp turn at a speed ~1e-17 before stop_speed is reached: it is declared at the first
      // step end with s < straight_stop x the slide's peak speed (s >= 1e-13 peak there: a step
      // changes s by at most 12x) while |sin phi| <= straight_angle (phi grows from ~1e-16 to at
      // most 1e-3 by then; a genuine 2-D approach against F_in that is this straight is rare:
      // phi <= 1e-2 at a speed 1e-12 of the peak).
      const bool turning = s < stop_speed && R > 0.0;
      const bool straight = s < straight_stop * peak && Fe < 0.0 &&
                            std::abs(Fp) <= straight_angle * std::hypot(Fin[0], Fin[1]);
      if (turning || straight) {
        {
          // the tail: s(sigma) ~ s exp(-R sigma), dt = s dsigma, dq = s^2 e dsigma; in error by
          // O(s |F_in|/R^2) (turning) or O(s^2) (straight)
          const double ts = sys_.time(b) + s / R;
          qx = sys_.x(b) + s * s / (2.0 * R) * c;
          qy = sys_.y(b) + s * s / (2.0 * R) * n;
          if (ts >= t_end_) { // (within 1e-12 of the end)
            at_rest(t_end_, t_end_, qx, qy);
            o_.final_state = {qx, qy, 0.0, 0.0};
            t = t_end_;
            return true;
          }
          t = ts;
          // samples between the last step and the stop (|v| < 1e-30): at rest
          while (next_ < out_.size() && out_[next_] < t) sample(out_[next_++], {qx, qy, 0.0, 0.0});
          return true;
        }
      }
    }
  }

  HarmonicForcing F_;
  SlideSystem sys_;
  double mu_s_, mu_k_, t_end_, wb_;
  State start_;
  SlideIntegrator slider_;
  Orbit o_;
  std::vector<double> out_;
  std::size_t next_ = 0;
  bool window_started_ = false;
  double h0_ = 1e-3;
  std::array<double, 3> seed_{}; // G0, a, b of the last seed
};

double max_diff(const std::array<double, 4>& a, const std::array<double, 4>& b) {
  double e = 0.0;
  for (std::size_t i = 0; i < 4; ++i) e = std::max(e, std::abs(a[i] - b[i]));
  return e;
}

} // namespace

Orbit integrate(const Scene& scene, double t_end, const Options& opt) {
  Orbit bad;
  bad.t_end = t_end;
  if (!scene.forcing.x.harmonic_only() || !scene.forcing.y.harmonic_only()) {
    bad.message = "only harmonic forcing is supported (the scene has a time series)";
    return bad;
  }
  if (!(t_end > 0.0) || !std::isfinite(t_end) || !(opt.rtol > 0.0)) {
    bad.message = "t_end and rtol must be finite and > 0";
    return bad;
  }
  if (!(scene.system.mu_s >= scene.system.mu_k)) {
    bad.message = "mu_s must be >= mu_k";
    return bad;
  }
  const QuietGsl quiet;
  Orbit o = Run(scene, t_end, opt, opt.rtol).run();
  if (!o.ok || !opt.estimate_error) return o;
  const Orbit c = Run(scene, t_end, opt, opt.rtol / 10.0).run();
  ErrorEstimate& e = o.error_estimate;
  if (!c.ok) {
    o.ok = false;
    o.message = "the companion run at rtol/10 failed: " + c.message;
    return o;
  }
  e.final_state = max_diff(o.final_state, c.final_state);
  e.amplitude = std::max(std::abs(o.max_abs_x - c.max_abs_x), std::abs(o.max_abs_y - c.max_abs_y));
  e.events_match = o.events.size() == c.events.size();
  e.event_time = e.event_position = 0.0;
  for (std::size_t i = 0; e.events_match && i < o.events.size(); ++i) {
    const Event &a = o.events[i], &b = c.events[i];
    if (a.kind != b.kind) {
      e.events_match = false;
      break;
    }
    e.event_time = std::max(e.event_time, std::abs(a.t - b.t));
    e.event_position = std::max({e.event_position, std::abs(a.x - b.x), std::abs(a.y - b.y)});
  }
  if (!e.events_match) e.event_time = e.event_position = std::numeric_limits<double>::infinity();
  e.samples = 0.0;
  for (std::size_t i = 0; i < o.samples.size() && i < c.samples.size(); ++i)
    e.samples = std::max(e.samples, max_diff(o.samples[i].state, c.samples[i].state));
  return o;
}

} // namespace coulomb2d::independent
