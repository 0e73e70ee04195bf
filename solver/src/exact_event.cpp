// The exact isotropic Coulomb model (docs/physics.md): the pieces shared by its solvers
// (exact_model.hpp) and the 2-D event-driven solver solve_exact_event.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <string>

#include <boost/math/tools/toms748_solve.hpp>
#include <boost/numeric/odeint/stepper/controlled_runge_kutta.hpp>
#include <boost/numeric/odeint/stepper/runge_kutta_fehlberg78.hpp>

#include "coulomb2d/exact_model.hpp"
#include "radau5.hpp"

namespace coulomb2d::exact {

namespace {
constexpr double eps = std::numeric_limits<double>::epsilon();

// TOMS 748 stops when the bracket is below 1e-14 + 4 ulp of the time.
struct TimeTolerance {
  bool operator()(double a, double b) const {
    return std::abs(b - a) <= 1e-14 + 4.0 * eps * std::max(std::abs(a), std::abs(b));
  }
};

} // namespace

double bracketed_root(const std::function<double(double)>& f, double a, double b, double fa,
                      double fb) {
  if (fa == 0.0) return a;
  if (fb == 0.0) return b;
  std::uintmax_t iterations = 200;
  const auto r = boost::math::tools::toms748_solve(f, a, b, fa, fb, TimeTolerance{}, iterations);
  // The side with the sign of f(b): the root is reached, never left behind.
  return r.second;
}

double sampling_frequency(const Forcing& forcing) {
  double w = 0.0;
  for (const AxisForcing* axis : {&forcing.x, &forcing.y}) {
    for (const Harmonic& h : axis->harmonics())
      if (h.beta != 0.0) w = std::max(w, std::abs(h.Omega));
    if (const Series* s = axis->series())
      w = std::max(w, std::numbers::pi * static_cast<double>(s->times().size() - 1) /
                          (s->end() - s->begin()));
  }
  return w;
}

double output_step(const Scene& scene) {
  double T = 2.0 * std::numbers::pi; // the natural period
  const double w = sampling_frequency(scene.forcing);
  if (w > 0.0) T = std::min(T, 2.0 * std::numbers::pi / w);
  return T / 64.0;
}

bool stop_is_reversal(Vec2 F_in, Vec2 dF_in, double mu_s) {
  const double f = norm(F_in);
  if (std::abs(f - mu_s) <= 64.0 * eps * std::max(1.0, mu_s)) return dot(F_in, dF_in) > 0.0;
  return f > mu_s;
}

namespace {

/// find_upcrossing with its state after a touch carried in and out: `armed` false means that g
/// has not yet fallen below -margin since the touch (find_breakaway's pieces of a series share
/// it).
std::optional<double> upcrossing(const std::function<double(double)>& g,
                                 const std::function<double(double)>& dg, double t0, double t1,
                                 double h, std::int64_t& calls, double margin, bool& armed) {
  if (!(t1 > t0)) return std::nullopt;
  // the root of f (g or dg) in [lo, hi], its evaluations counted
  const auto root = [&calls](const std::function<double(double)>& f, double lo, double hi,
                             double f_lo, double f_hi) {
    return bracketed_root(
        [&](double t) {
          ++calls;
          return f(t);
        },
        lo, hi, f_lo, f_hi);
  };
  const auto n = static_cast<std::int64_t>(std::ceil((t1 - t0) / h));
  double a = t0, ga = g(a), da = dg(a);
  calls += 2;
  armed = armed || ga < -margin;
  for (std::int64_t k = 1; k <= n; ++k) {
    const double b = k == n ? t1 : t0 + static_cast<double>(k) * (t1 - t0) / static_cast<double>(n);
    const double gb = g(b), db = dg(b);
    calls += 2;
    if (!armed && da < 0.0 && db > 0.0) { // a local minimum in (a, b): below -margin, armed there
      const double tm = root(dg, a, b, da, db);
      const double gm = g(tm);
      ++calls;
      if (gm < -margin) {
        armed = true;
        a = tm;
        ga = gm;
        da = 0.0; // (the minimum: no maximum between it and b)
      }
    }
    if (!armed) {
      armed = gb < -margin;
      a = b;
      ga = gb;
      da = db;
      continue;
    }
    if (ga < 0.0 && gb > margin) return root(g, a, b, ga, gb);
    if (ga < 0.0 && da > 0.0 && db < 0.0) { // a local maximum in (a, b): does it reach zero?
      const double tm = root(dg, a, b, da, db);
      const double gm = g(tm);
      ++calls;
      if (gm > margin) return root(g, a, tm, ga, gm);
    }
    a = b;
    ga = gb;
    da = db;
  }
  return std::nullopt;
}

} // namespace

std::optional<double> find_upcrossing(const std::function<double(double)>& g,
                                      const std::function<double(double)>& dg, double t0, double t1,
                                      double h, std::int64_t& calls, double margin,
                                      bool after_touch) {
  bool armed = !after_touch;
  return upcrossing(g, dg, t0, t1, h, calls, margin, armed);
}

std::optional<double> find_breakaway(const Forcing& forcing, Vec2 q_s, double mu_s, double t0,
                                     double t1, double h, std::int64_t& calls, bool after_touch) {
  const double F_max = std::hypot(forcing.x.amplitude_bound(), forcing.y.amplitude_bound());
  if (norm(q_s) + F_max < mu_s * (1.0 - 1e-12)) return std::nullopt; // |F - q_s| < mu_s always
  const auto g = [&](double t) {
    const Vec2 f = forcing.value(t) - q_s;
    return dot(f, f) - mu_s * mu_s;
  };
  const auto dg = [&](double t) { return 2.0 * dot(forcing.value(t) - q_s, forcing.rate(t)); };
  // |F_in| must exceed mu_s beyond round-off (64 eps of mu_s^2): a touch is not a breakaway
  const double margin = 64.0 * eps * std::max(mu_s * mu_s, 1e-300);
  bool armed = !after_touch;
  if (forcing.harmonic_only()) return upcrossing(g, dg, t0, t1, h, calls, margin, armed);
  // A series: piece by piece between its sample times. On a linear piece F is linear and g a
  // quadratic (plus the harmonic part, none in a scene file): its samples at the piece's ends
  // and the check of a local maximum between them find any crossing; a cubic piece is sampled
  // at least 8 times (g of degree 6 there).
  const bool cubic =
      (forcing.x.series() && forcing.x.series()->interpolation() == Series::Interpolation::cubic) ||
      (forcing.y.series() && forcing.y.series()->interpolation() == Series::Interpolation::cubic);
  for (double a = t0; a < t1;) {
    const double b = std::min(forcing.next_breakpoint(a), t1);
    const double hp = cubic ? std::min(h, (b - a) / 8.0) : h;
    if (const auto r = upcrossing(g, dg, a, b, hp, calls, margin, armed)) return r;
    a = b;
  }
  return std::nullopt;
}

Sample Recorder::slip_sample(const Scene& scene, double t, const State& s, Vec2 direction) {
  Sample out;
  out.t = t;
  out.state = s;
  const Vec2 F_in = input_force(scene.system, scene.forcing.value(t), position(s), velocity(s));
  out.friction = scene.system.mu_k * direction;
  out.accel = F_in - out.friction;
  out.theta = norm(direction) > 0.0 ? std::atan2(direction.y, direction.x)
                                    : std::numeric_limits<double>::quiet_NaN();
  out.mode = Mode::slip;
  return out;
}

Sample Recorder::stick_sample(const Scene& scene, double t, Vec2 q) {
  Sample out;
  out.t = t;
  out.state = make_state(q, {});
  // Static friction balances F_in up to mu_s. At a breakaway |F_in| = mu_s; a start from rest
  // with |F_in| > mu_s (no stick at all) records the static limit mu_s along F_in.
  const Vec2 F_in = scene.forcing.value(t) - q;
  const double m = norm(F_in);
  out.friction = m > scene.system.mu_s ? F_in * (scene.system.mu_s / m) : F_in;
  out.accel = {};
  out.theta = norm(out.friction) > 0.0 ? std::atan2(out.friction.y, out.friction.x)
                                       : std::numeric_limits<double>::quiet_NaN();
  out.mode = Mode::stick;
  return out;
}

void Recorder::sample(const Sample& s) {
  if (sink_ && !(s.t < sink_t_)) { // (keep time order, as below)
    (*sink_)(s);
    sink_t_ = s.t;
  }
  if (s.t < record_from_) return;
  if (!sol_.samples.empty() && s.t < sol_.samples.back().t) return; // keep time order
  sol_.samples.push_back(s);
}

bool Recorder::event(EventKind kind, const Sample& before, const Sample& after) {
  sample(before);
  sample(after);
  return mark(kind, after.t, position(after.state));
}

bool Recorder::mark(EventKind kind, double t, Vec2 q) {
  if (t >= events_from_) sol_.events.push_back({kind, t, q});
  ++sol_.stats.events;
  const Sample after{t, {}, {}, {}, 0.0, Mode::slip};
  if (ring_.size() < static_cast<std::size_t>(chatter_events) + 1) {
    ring_.push_back(after.t);
  } else {
    ring_[next_] = after.t;
    next_ = (next_ + 1) % ring_.size();
  }
  if (ring_.size() == static_cast<std::size_t>(chatter_events) + 1) {
    const double oldest = ring_[next_]; // the ring holds the last chatter_events + 1 times
    if (after.t - oldest <= chatter_span) {
      char buf[160];
      std::snprintf(buf, sizeof buf, "%d events within %.3g (bound %.3g) at t = %.17g",
                    chatter_events + 1, t - oldest, chatter_span, t);
      fail(Status::chattering, buf);
      return false;
    }
  }
  if (sol_.stats.events > event_budget) {
    fail(Status::chattering, "event budget of " + std::to_string(event_budget) + " exceeded");
    return false;
  }
  return true;
}

double forcing_curvature_bound(const Forcing& forcing) {
  return std::hypot(forcing.x.amplitude_bound() * std::pow(forcing.x.max_frequency(), 2),
                    forcing.y.amplitude_bound() * std::pow(forcing.y.max_frequency(), 2));
}

std::optional<StopExtrapolation> extrapolate_stop(const Scene& scene, double t, const State& x) {
  return extrapolate_stop(scene, t, x, forcing_curvature_bound(scene.forcing));
}

std::optional<StopExtrapolation> extrapolate_stop(const Scene& scene, double t, const State& x,
                                                  double curvature_bound) {
  const System& sy = scene.system;
  const Vec2 v = velocity(x);
  const double sp = norm(v);
  if (!(sp > 0.0)) return std::nullopt;
  const Vec2 e = v / sp;
  const Vec2 F_in = input_force(sy, scene.forcing.value(t), position(x), v);
  const double rate = sy.mu_k - dot(F_in, e); // -ds/dt
  if (!(rate > 0.0)) return std::nullopt;
  const double nf = norm(F_in);
  const Vec2 ep{-e.y, e.x};
  const double fperp = dot(F_in, ep);
  const double sin2 = nf > 0.0 ? (fperp / nf) * (fperp / nf) : 0.0;
  const double w = std::abs(fperp) / sp; // |de/dt|
  const Vec2 a = F_in - sy.mu_k * e;
  const double xi = std::max(sy.xi_x, sy.xi_y);
  const Vec2 dF = scene.forcing.rate(t);
  const Vec2 dF_in = dF - v - Vec2{sy.xi_x * a.x, sy.xi_y * a.y}; // F_in = F - q - Xi v
  // The turning: e relaxes towards the line of F_in as ((t* - t)/tau)^(|F_in|/rate), which
  // changes the rate by |F_in| sin^2/2 over the remaining approach (integrated): a time error
  // of tau |F_in| sin^2/rate (twice that, as a margin).
  const double tau1 = sp / rate;
  const double turn = tau1 * nf * sin2 / rate;
  // First order: rate changes in time by |rate'| <= |F'| + |v| + xi |a| (through F_in' =
  // F' - v - Xi a) besides the turning.
  const double drift = norm(dF) + sp + xi * norm(a);
  StopExtrapolation r;
  r.rate = rate;
  r.excess = nf - sy.mu_k;
  r.drift = drift;
  r.tau = tau1;
  r.error_t = turn + tau1 * tau1 * drift / rate;
  r.error_q = sp * w * tau1 * tau1 / 2.0 + drift * tau1 * tau1 * tau1 / 6.0;
  r.error = std::max(r.error_t, r.error_q);
  r.q_stop = position(x) + (0.5 * sp * tau1) * e;
  r.order = 1;
  if (scene.forcing.harmonic_only()) {
    // Second order: r1 = d rate/dt = -(F_in'.e + F_in.e'), F_in.e' = fperp^2/|v|, exact; the
    // neglected term is bounded by tau^3 |rate''|/(6 rate) with |rate''| <= |F_in''| +
    // 2 |F_in'| w + |F_in| (w^2 + |e''|), |e''| <= (|F_in''| + 2 |F_in'| w)/|F_in| ... bounded
    // by the same terms, and |F_in''| <= |F''| + |a| + xi (|F_in'| + mu_k w), |F''| <=
    // curvature_bound (forcing_curvature_bound).
    const double r1 = -(dot(dF_in, e) + fperp * fperp / sp);
    const double ndF = norm(dF_in);
    const double Fpp = curvature_bound + norm(a) + xi * (ndF + sy.mu_k * w);
    const double rpp = Fpp + 2.0 * ndF * w + nf * w * w + (Fpp + 2.0 * ndF * w);
    const double tau2 = tau1 - r1 * tau1 * tau1 / (2.0 * rate);
    const double err_t = turn + std::abs(r1) * std::abs(tau2 - tau1) * tau1 / rate + // iterate
                         tau2 * tau2 * tau2 * rpp / (6.0 * rate);
    const double err_q =
        sp * w * tau2 * tau2 / 2.0 + rpp * std::pow(tau2, 4) / 24.0 + rate * err_t * err_t / 2.0;
    const double error2 = std::max(err_t, err_q);
    if (tau2 > 0.0 && error2 < r.error) {
      r.tau = tau2;
      r.error = error2;
      r.error_t = err_t;
      r.error_q = err_q;
      // the distance along e: s tau - rate tau^2/2 - r1 tau^3/6
      r.q_stop =
          position(x) + (sp * tau2 - rate * tau2 * tau2 / 2.0 - r1 * tau2 * tau2 * tau2 / 6.0) * e;
      r.order = 2;
    }
  }
  return r;
}

void Recorder::stick(double begin, double end, Vec2 q) {
  if (!(end > begin)) return;
  ++sol_.stats.stick_intervals;
  if (end >= events_from_) sol_.stick_intervals.push_back({begin, end, q});
}

void Recorder::fail(Status status, std::string message) {
  sol_.status = status;
  sol_.message = std::move(message);
}

} // namespace coulomb2d::exact

// g++ 12 reports the uninitialised scratch arrays of odeint's Runge-Kutta steppers when the
// controlled stepper copies them at construction (they are written before they are read).
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#pragma GCC diagnostic ignored "-Wuninitialized"

namespace coulomb2d {

namespace {

namespace odeint = boost::numeric::odeint;
using exact::Recorder;
using State5 = std::array<double, 5>; // (t - t_base, x, y, x', y') of the approach phase

constexpr double eps2 = std::numeric_limits<double>::epsilon();

/// The slip right-hand side in time t, Eqs. (10)-(11) with F_mu = mu_k v/|v|; at v = 0 (the start
/// of a slide) the friction direction is F_in/|F_in|. Within one step the friction direction is
/// continued smoothly through a stop: e = sgn(v.v_ref) v/|v| with v_ref the velocity at the step
/// start (F_in/|F_in| from rest). Before the stop this is the law itself; past it, it is the slide
/// continued with the friction it had (in 1-D: the closed-form slide continued past z' = 0), so a
/// single step of length tau is a smooth function of tau whose v.v_ref has a simple root at the
/// stop, which TOMS 748 locates.
struct SlipSystem {
  const Scene* scene;
  std::int64_t* calls;
  Vec2 v_ref;
  /// A straight step's friction direction (zero: none): see EventSolver::slide.
  Vec2 frozen{};
  void operator()(const State& s, State& ds, double t) const {
    ++*calls;
    const Vec2 v = velocity(s);
    const Vec2 F_in = exact::input_force(scene->system, forcing(t), position(s), v);
    const double sp = norm(v);
    Vec2 e = frozen;
    if (e.x == 0.0 && e.y == 0.0) {
      e = sp > 0.0 ? v / sp : exact::unit_or_zero(F_in);
      if (dot(v, v_ref) < 0.0) e = -e;
    }
    const Vec2 a = F_in - scene->system.mu_k * e;
    ds = {v.x, v.y, a.x, a.y};
  }
  // F(t) remembered for the last 4 times: a Radau step evaluates its 3 stage times once per
  // Newton iteration (the forcing is a quarter of the cost of a stiff step otherwise).
  Vec2 forcing(double t) const {
    for (int i = 0; i < 4; ++i)
      if (cache_t_[i] == t) return cache_F_[i];
    next_ = (next_ + 1) % 4;
    cache_t_[next_] = t;
    return cache_F_[next_] = scene->forcing.value(t);
  }
  mutable double cache_t_[4] = {
      std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN(),
      std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()};
  mutable Vec2 cache_F_[4] = {};
  mutable int next_ = 0;
};

/// The Jacobian of SlipSystem for the stiff steps (radau5.hpp). The friction term
/// -mu_k sgn(v.v_ref) v/|v| has the derivative -mu_k sgn(v.v_ref) (I - e e^T)/|v|: the friction
/// direction relaxes on the time scale |v|/mu_k, which makes slow slides stiff for explicit
/// steps. At rest (the start of a slide) the speed is that the step reaches halfway along the
/// start direction v_ref: |v'| h/2, or at a breakaway with |F_in| = mu_k, d|F_in|/dt h^2/8. The
/// Newton iteration converges whatever the Jacobian, so this scale costs iterations at most.
struct SlipJacobian {
  const SlipSystem* f;
  void operator()(const State& x, double t, double h, const State& dx, detail::Mat4& J) const {
    const Scene& sc = *f->scene;
    const Vec2 v = velocity(x);
    double sp = norm(v);
    Vec2 e = sp > 0.0 ? v / sp : exact::unit_or_zero(f->v_ref);
    const double sign = dot(v, f->v_ref) < 0.0 ? -1.0 : 1.0;
    if (sp == 0.0)
      sp = std::max(0.5 * h * std::hypot(dx[2], dx[3]),
                    0.125 * h * h * std::abs(dot(e, sc.forcing.rate(t))));
    const double k = sp > 0.0 ? sign * sc.system.mu_k / sp : 0.0;
    J = {};
    J[0][2] = J[1][3] = 1.0;
    J[2][0] = J[3][1] = -1.0;
    J[2][2] = -sc.system.xi_x - k * (1.0 - e.x * e.x);
    J[2][3] = J[3][2] = k * e.x * e.y;
    J[3][3] = -sc.system.xi_y - k * (1.0 - e.y * e.y);
  }
};

/// The same slide in the variable sigma with dt/dsigma = |v| (the approach to a stop): with
/// v = |v| e the speed obeys d|v|/dt = F_in.e - mu_k and the direction de/dt = F_in,perp/|v|,
/// which is singular at the stop (the (t* - t)^p terms). In sigma the system
///   dt/dsigma = |v|,  dq/dsigma = |v| v,  dv/dsigma = |v| F_in - mu_k v
/// is smooth: the stop becomes an equilibrium approached exponentially at the rate
/// mu_k - F_in.e, and a fixed-accuracy step covers a fixed fraction of the remaining speed.
struct ApproachSystem {
  const Scene* scene;
  double t_base;
  std::int64_t* calls;
  void operator()(const State5& u, State5& du, double /*sigma*/) const {
    ++*calls;
    const Vec2 q{u[1], u[2]}, v{u[3], u[4]};
    const double t = t_base + u[0];
    const Vec2 F_in = exact::input_force(scene->system, scene->forcing.value(t), q, v);
    const double sp = norm(v);
    const Vec2 dv = sp * F_in - scene->system.mu_k * v;
    du = {sp, sp * v.x, sp * v.y, dv.x, dv.y};
  }
};

/// The Jacobian of ApproachSystem (u = (t - t_base, q, v), f = (|v|, |v| v, |v| F_in - mu_k v)):
/// smooth in sigma, no 1/|v| (the friction direction's relaxation is the linear -mu_k v), for
/// the implicit sigma steps where that relaxation (rate mu_k) is much faster than the approach
/// (rate mu_k - F_in.e).
struct ApproachJacobian {
  const ApproachSystem* f;
  void operator()(const State5& u, double /*sigma*/, double /*h*/, const State5& /*du*/,
                  detail::MatN<5>& J) const {
    const Scene& sc = *f->scene;
    const Vec2 q{u[1], u[2]}, v{u[3], u[4]};
    const double t = f->t_base + u[0];
    const Vec2 F_in = exact::input_force(sc.system, sc.forcing.value(t), q, v);
    const Vec2 dF = sc.forcing.rate(t);
    const double sp = norm(v);
    const Vec2 e = sp > 0.0 ? v / sp : Vec2{};
    const double mu = sc.system.mu_k;
    J = {};
    J[0][3] = e.x;
    J[0][4] = e.y;
    J[1][3] = v.x * e.x + sp;
    J[1][4] = v.x * e.y;
    J[2][3] = v.y * e.x;
    J[2][4] = v.y * e.y + sp;
    J[3][0] = sp * dF.x;
    J[3][1] = -sp;
    J[3][3] = F_in.x * e.x - sp * sc.system.xi_x - mu;
    J[3][4] = F_in.x * e.y;
    J[4][0] = sp * dF.y;
    J[4][2] = -sp;
    J[4][3] = F_in.y * e.x;
    J[4][4] = F_in.y * e.y - sp * sc.system.xi_y - mu;
  }
};

/// The slide with the velocity in polar form, p = (x, y, s, theta), v = s (cos theta, sin theta)
/// (theta the friction direction angle): Eqs. (10)-(11) with F_mu = mu_k e, e = (cos theta,
/// sin theta), e_perp = (-sin theta, cos theta), are
///   q' = s e,  s' = F_in.e - mu_k,  theta' = F_in.e_perp / s,
/// the law itself for s > 0 (and, for s < 0 within a step, the slide continued with the friction
/// it had, as SlipSystem's sgn(v.v_ref)). For the stiff slides (radau5.hpp) away from rest and
/// from a stop. Why: in (x, y, vx, vy) the friction's Jacobian -mu_k (I - e e^T)/|v| turns with
/// e, and Radau's simplified Newton iteration uses one Jacobian for its three stages: along a
/// slide that turns at the rate w, a step h sees e turn by ~ w h between the stages, and the
/// iteration contracts by ~ h (w h)^2 mu_k/|v| (the turned Jacobian maps an error across e into
/// one along e, amplified by h mu_k/|v| there, and back by w h), i.e. the steps are held to
/// ~ (|v|/(mu_k w^2))^(1/3) by the iteration, not by the error (measured: contraction 0.14 at
/// h = 3.5e-3, divergence at 7e-3 on the circle of radius 2.9e-8, where that bound is 3.4e-3;
/// 1.4 rejected steps per accepted one). In polar form the stiff mode is theta itself,
/// d theta'/d theta = -F_in.e/s - e_perp.Xi e_perp, and the Jacobian no longer turns with e.
struct PolarSlipSystem {
  const Scene* scene;
  std::int64_t* calls;
  void operator()(const State& p, State& dp, double t) const {
    ++*calls;
    const double s = p[2], c = std::cos(p[3]), sn = std::sin(p[3]);
    const Vec2 e{c, sn}, ep{-sn, c};
    const Vec2 F_in =
        exact::input_force(scene->system, scene->forcing.value(t), {p[0], p[1]}, s * e);
    dp = {s * c, s * sn, dot(F_in, e) - scene->system.mu_k, dot(F_in, ep) / s};
  }
};

/// The Jacobian of PolarSlipSystem (F_in = F - q - Xi s e; Xi = diag(xi_x, xi_y)).
struct PolarSlipJacobian {
  const PolarSlipSystem* f;
  void operator()(const State& p, double t, double /*h*/, const State& /*dp*/,
                  detail::Mat4& J) const {
    const System& sy = f->scene->system;
    const double s = p[2], c = std::cos(p[3]), sn = std::sin(p[3]);
    const Vec2 e{c, sn}, ep{-sn, c};
    const Vec2 F_in = exact::input_force(sy, f->scene->forcing.value(t), {p[0], p[1]}, s * e);
    const double fe = dot(F_in, e), fp = dot(F_in, ep);
    const double xee = sy.xi_x * c * c + sy.xi_y * sn * sn; // e.Xi e
    const double xpp = sy.xi_x * sn * sn + sy.xi_y * c * c; // e_perp.Xi e_perp
    const double xpe = (sy.xi_y - sy.xi_x) * c * sn;        // e_perp.Xi e
    J = {};
    J[0][2] = c;
    J[0][3] = -s * sn;
    J[1][2] = sn;
    J[1][3] = s * c;
    J[2][0] = -c;
    J[2][1] = -sn;
    J[2][2] = -xee;
    J[2][3] = fp - s * xpe;
    J[3][0] = sn / s;
    J[3][1] = -c / s;
    J[3][2] = -xpe / s - fp / (s * s);
    J[3][3] = -xpp - fe / s;
  }
};

/// (x, y, vx, vy) <-> (x, y, s, theta), and a Cartesian derivative a = f(x) in polar form
/// (v' = s' e + s theta' e_perp).
State to_polar(const State& x) {
  return {x[0], x[1], std::hypot(x[2], x[3]), std::atan2(x[3], x[2])};
}
State from_polar(const State& p) {
  return {p[0], p[1], p[2] * std::cos(p[3]), p[2] * std::sin(p[3])};
}
State rate_to_polar(const State& p, const State& a) {
  const Vec2 e{std::cos(p[3]), std::sin(p[3])}, ep{-e.y, e.x}, dv{a[2], a[3]};
  return {a[0], a[1], dot(dv, e), dot(dv, ep) / p[2]};
}

bool finite(const State& s) {
  return std::all_of(s.begin(), s.end(), [](double a) { return std::isfinite(a); });
}

Vec2 direction_of(Vec2 v, Vec2 at_rest) {
  const double sp = norm(v);
  return sp > 0.0 ? v / sp : at_rest;
}

template <class F> double root_on(F&& f, double a, double b, double fa, double fb) {
  if (fa == 0.0) return a;
  if (fb == 0.0) return b;
  std::uintmax_t it = 200;
  struct Tol {
    bool operator()(double x, double y) const {
      return std::abs(y - x) <= 1e-15 * std::max(std::abs(x), std::abs(y)) + 1e-300;
    }
  };
  return boost::math::tools::toms748_solve(f, a, b, fa, fb, Tol{}, it).second;
}

enum class SlideEnd { end, stop, failed };

/// The event-driven solver: a slide is a sequence of controlled Runge-Kutta-Fehlberg 7(8) steps
/// in t, Radau IIA steps where the friction direction's relaxation makes it stiff; a turning
/// stop is approached by Radau steps in t (the tail) and extrapolated once that is accurate to
/// the tolerance, or, when those steps fail, in the sigma form (ApproachSystem: rkf78 steps, or
/// Radau IIA steps where the approach is stiff in sigma) until the speed vanishes or grows
/// again; a straight stop is a root (a straight motion's steps hold the friction direction on
/// its line); a stick phase is a breakaway search.
class EventSolver {
public:
  EventSolver(const Scene& scene, const SolveOptions& options, exact::EventDiagnostics* diag)
      : scene_(scene), options_(options), diag_(diag), rec_(sol_, options),
        t_end_(run_duration(scene)), h_out_(exact::output_step(scene)),
        rtol_(effective_rtol(scene.run)), atol_(effective_atol(scene.run)) {
    sol_.solver = "exact/event-2d";
    sol_.exact_stick = true;
    sol_.t_begin = std::max(0.0, options.record_from);
  }

  Solution run() {
    double t = 0.0;
    State x = scene_.start;
    const System& sys = scene_.system;
    bool stuck = false;
    Vec2 e0{}; // the direction of a slide that starts from rest
    if (norm(velocity(x)) == 0.0) {
      const Vec2 q = position(x);
      const Vec2 F_in = scene_.forcing.value(0.0) - q;
      if (exact::stop_is_reversal(F_in, scene_.forcing.rate(0.0), sys.mu_s)) {
        e0 = exact::unit_or_zero(F_in);
        if (!rec_.event(EventKind::breakaway, Recorder::stick_sample(scene_, 0.0, q),
                        Recorder::slip_sample(scene_, 0.0, x, e0)))
          return finish(t, x);
      } else {
        stuck = true;
        rec_.sample(Recorder::stick_sample(scene_, 0.0, q));
      }
    } else {
      rec_.sample(Recorder::slip_sample(scene_, 0.0, x, direction_of(velocity(x), {})));
    }
    dt_ = h_out_ / 8.0;
    while (t < t_end_) {
      if (stuck) {
        const Vec2 q = position(x);
        const auto tb = exact::find_breakaway(scene_.forcing, q, sys.mu_s, t, t_end_, h_out_,
                                              sol_.stats.rhs_calls);
        const double t_stop = tb.value_or(t_end_);
        if (rec_.records(t_stop))
          for (double k = next_output(t); k * h_out_ < t_stop; k += 1.0)
            rec_.sample(Recorder::stick_sample(scene_, k * h_out_, q));
        rec_.stick(t, t_stop, q);
        if (!tb) {
          rec_.sample(Recorder::stick_sample(scene_, t_end_, q));
          t = t_end_;
          break;
        }
        t = *tb;
        e0 = exact::unit_or_zero(scene_.forcing.value(t) - q);
        stuck = false;
        if (!rec_.event(EventKind::breakaway, Recorder::stick_sample(scene_, t, q),
                        Recorder::slip_sample(scene_, t, x, e0)))
          return finish(t, x);
        continue;
      }
      const SlideEnd end = slide(x, t, e0);
      if (end == SlideEnd::failed) return finish(t, x);
      if (end == SlideEnd::end) break;
      // a stop at (t, q): stick, or an instant reversal along F_in
      const Vec2 q = position(x);
      const Vec2 F_in = scene_.forcing.value(t) - q;
      const Sample before = Recorder::slip_sample(scene_, t, x, last_direction_);
      if (exact::stop_is_reversal(F_in, scene_.forcing.rate(t), sys.mu_s)) {
        e0 = exact::unit_or_zero(F_in);
        if (!rec_.event(EventKind::reversal, before, Recorder::slip_sample(scene_, t, x, e0)))
          return finish(t, x);
      } else {
        stuck = true;
        if (!rec_.event(EventKind::stop, before, Recorder::stick_sample(scene_, t, q)))
          return finish(t, x);
      }
    }
    return finish(t, x);
  }

private:
  Solution finish(double t, const State& x) {
    sol_.t_end = t;
    sol_.final_state = x;
    return std::move(sol_);
  }

  // The first time a sample is kept or streamed: record_from, or 0 with a sink.
  double output_from() const { return options_.sink ? 0.0 : options_.record_from; }

  // The index k of the first output time k h_out strictly after t and not before output_from().
  double next_output(double t) const {
    double k = std::max(std::floor(t / h_out_) + 1.0, std::ceil(output_from() / h_out_));
    while (k * h_out_ <= t) k += 1.0;
    return k;
  }

  // The state at tk inside an accepted stiff step from (x, t) (f(x, t) = a0): one fresh Radau
  // step of length tk - t, or, where its Newton iteration does not converge, the steps its
  // controller proposes from there (at most 64 attempts). False when tk is not reached.
  template <class R>
  static bool output_radau_step(R& radau, const State& x, double t, const State& a0, double tk,
                                State& y) {
    radau.reset();
    State z = x;
    double tz = t, h = tk - t;
    for (int attempt = 0; attempt < 64 && tz < tk; ++attempt) {
      const double hh = std::min(h, tk - tz);
      State z1;
      double h_next = hh;
      const bool ok = tz == t ? radau.try_step(z, tz, a0, z1, hh, h_next)
                              : radau.try_step(z, tz, z1, hh, h_next);
      if (ok) {
        z = z1;
        tz = hh == tk - tz ? tk : tz + hh;
      }
      h = h_next;
    }
    y = z;
    return tz >= tk;
  }

  bool count_step(double t) {
    ++sol_.stats.steps;
    if (options_.progress && sol_.stats.steps % 256 == 0)
      options_.progress(std::min(1.0, t / t_end_));
    if (sol_.stats.steps > scene_.run.max_steps) {
      rec_.fail(Status::step_budget, "step budget of " + std::to_string(scene_.run.max_steps) +
                                         " exceeded at t = " + std::to_string(t));
      return false;
    }
    return true;
  }

  // Every rejected step passes here: a step underflow, or (a bound on the rejections, so that
  // no cycle of rejected steps can run unbounded) more rejections than run.max_steps.
  bool underflow(double t, double dt) {
    if (sol_.stats.rejected > scene_.run.max_steps) {
      rec_.fail(Status::step_budget, "more than " + std::to_string(scene_.run.max_steps) +
                                         " rejected steps at t = " + std::to_string(t));
      return true;
    }
    if (dt > 16.0 * eps2 * std::abs(t) + 1e-300) return false;
    rec_.fail(Status::step_underflow,
              "step size " + std::to_string(dt) + " at t = " + std::to_string(t));
    return true;
  }

  // A slide from (x, t), with e0 the start direction if v = 0. Returns at the end of the run, or
  // at a stop with x = (q*, 0) and t = t*.
  SlideEnd slide(State& x, double& t, Vec2 e0) {
    const Scene& sc = scene_;
    SlipSystem sys{&sc, &sol_.stats.rhs_calls, e0};
    auto stepper = odeint::controlled_runge_kutta<odeint::runge_kutta_fehlberg78<State>>(
        odeint::default_error_checker<double, odeint::array_algebra, odeint::default_operations>(
            atol_, rtol_, 1.0, 1.0));
    odeint::runge_kutta_fehlberg78<State> single;
    const auto rhs = [&sys](const State& y, State& dy, double tt) { sys(y, dy, tt); };
    const auto jac = [&sys](const State& y, double tt, double h, const State& dy, detail::Mat4& J) {
      SlipJacobian{&sys}(y, tt, h, dy, J);
    };
    detail::RadauStats radau_stats;
    detail::Radau5<decltype(rhs), decltype(jac)> radau(rhs, jac, rtol_, atol_, radau_stats);
    // The output samples' copy of the system and its Radau stepper (their f calls counted in
    // stats.output_calls: the computation's steps and counts do not see them).
    SlipSystem out_sys{&sc, &sol_.stats.output_calls, e0};
    const auto out_rhs = [&out_sys](const State& y, State& dy, double tt) { out_sys(y, dy, tt); };
    const auto out_jac = [&out_sys](const State& y, double tt, double h, const State& dy,
                                    detail::Mat4& J) { SlipJacobian{&out_sys}(y, tt, h, dy, J); };
    detail::RadauStats out_stats;
    detail::Radau5<decltype(out_rhs), decltype(out_jac)> out_radau(out_rhs, out_jac, rtol_, atol_,
                                                                   out_stats);
    // The stiff steps away from rest and from a stop in polar form (PolarSlipSystem), with their
    // own output copy.
    PolarSlipSystem psys{&sc, &sol_.stats.rhs_calls};
    const auto prhs = [&psys](const State& y, State& dy, double tt) { psys(y, dy, tt); };
    const auto pjac = [&psys](const State& y, double tt, double h, const State& dy,
                              detail::Mat4& J) { PolarSlipJacobian{&psys}(y, tt, h, dy, J); };
    detail::Radau5<decltype(prhs), decltype(pjac)> pradau(prhs, pjac, rtol_, atol_, radau_stats);
    PolarSlipSystem out_psys{&sc, &sol_.stats.output_calls};
    const auto out_prhs = [&out_psys](const State& y, State& dy, double tt) {
      out_psys(y, dy, tt);
    };
    const auto out_pjac = [&out_psys](const State& y, double tt, double h, const State& dy,
                                      detail::Mat4& J) {
      PolarSlipJacobian{&out_psys}(y, tt, h, dy, J);
    };
    detail::Radau5<decltype(out_prhs), decltype(out_pjac)> out_pradau(out_prhs, out_pjac, rtol_,
                                                                      atol_, out_stats);
    bool last_polar = false; // the last accepted step was a polar Radau step
    bool last_stiff = false; // the last accepted step was a Radau step
    int tail_rejects = 0;    // rejected Radau steps of the approach tail
    bool unfreeze = false;   // the last straight step left the line: the next one is not
    Vec2 line{};             // the direction of the last straight step (zero: none)
    v_peak_ = norm(velocity(x));
    while (t < t_end_) {
      on_force_line(t, x);
      const Vec2 v0 = velocity(x);
      const double sp = norm(v0);
      v_peak_ = std::max(v_peak_, sp);
      sys.v_ref = sp > 0.0 ? v0 : e0;
      // On a straight motion its line (below) is the direction: v/|v| is round-off across it.
      sys.frozen = line;
      State a0;
      sys(x, a0, t);
      const Vec2 e = line.x != 0.0 || line.y != 0.0 ? line : direction_of(v0, e0);
      last_direction_ = e;
      const Vec2 acc{a0[ivx], a0[ivy]};
      const double sdot = dot(acc, e);
      // The approach guard: the speed is predicted to vanish within a few steps while the
      // direction is not along the line of F_in. The stop is extrapolated as soon as that is as
      // accurate as the tolerance asks (exact::extrapolate_stop, error <= atol); until then
      // Radau steps in t (the tail), each at most tail_fraction of the predicted time to the
      // stop, where the direction's approach to the line of F_in, ~ (t* - t)^p with
      // p = |F_in|/rate, is smooth enough for them (p > tail_p); otherwise, or when they fail
      // (tail_budget rejections in this slide), the approach continues in sigma.
      // A straight approach (collinear motion, the angle at round-off, |sin| <= 1e-13) stays in
      // t and its stop is located by the root.
      double tail_cap = 0.0;
      if (sp > 0.0 && sdot < 0.0 && sp / -sdot < approach_factor * std::max(dt_, h_out_)) {
        const Vec2 F_in = acc + sc.system.mu_k * e;
        if (std::abs(cross(e, F_in)) > straight * norm(F_in)) {
          const auto stop = exact::extrapolate_stop(sc, t, x, curvature_bound_);
          if (stop &&
              (accurate(*stop) || (sp <= stop_speed_limit() && ends_within_tolerance(t, x))))
            return stop_at(*stop, x, t);
          if (stop && norm(F_in) > tail_p * stop->rate && tail_rejects < tail_budget) {
            tail_cap = tail_fraction * sp / -sdot;
          } else {
            const SlideEnd r = approach(x, t);
            if (r != SlideEnd::end || t >= t_end_) return r;
            tail_rejects = 0;
            continue; // the speed grows again (a sharp turn), or the direction has converged
          }
        }
      }
      const bool in_tail = tail_cap > 0.0;
      double dt = std::min({dt_, t_end_ - t, in_tail ? tail_cap : dt_});
      State x1;
      double t1 = t;
      // Stiff slides (Radau IIA, radau5.hpp): the friction direction relaxes at the rate
      // mu_k/|v|, and an explicit step longer than about |v|/(2 mu_k) is held back by that
      // relaxation however smooth the motion (the circle at rtol 1e-10: h = 0.07 with
      // mu_k/|v| = 8.5). A step is stiff when mu_k dt > stiff |v| for the proposed dt; from rest
      // always (the relaxation rate there is ~ mu_k/(|v'| tau)) unless F_in keeps its direction
      // (a straight start: no perpendicular dynamics). A Radau step cost about 2.5 rkf78 steps
      // (measured with the 4x4 LU), so it takes over where it is proposed steps above |v|/mu_k;
      // with the 2x2 solves it is cheaper, but lower thresholds (0.5, 0.3) measured slower on
      // Figs. 6 and 7-left at the rtol of their 1e-10 runs (faster on the circle at 1e-10).
      const Vec2 dF = sc.forcing.rate(t);
      const bool turning_start = std::abs(cross(e0, dF)) > 1e-12 * norm(dF);
      const Vec2 F_now = acc + sc.system.mu_k * e;
      const bool straight_now = std::abs(cross(e, F_now)) <= straight * norm(F_now);
      // (A switch with hysteresis was tried twice: explicit steps handing over at mu_k dt > 0.4 |v|
      // cycled between rejected steps of both kinds; Radau kept while mu_k dt > 0.1 |v| (after
      // the growth cap) took 9 ... 50 % fewer f calls but no less time, its calls being dearer.)
      // Not stiff only where the step will be a straight one (line_holds, below): v along F_in
      // is not enough. With F_in turning the step is not straight, the perpendicular mode is
      // there, and an explicit step of mu_k dt >> |v| was rejected down to dt = 2.4e-13 and then
      // accepted with |v| 3.6e-16 -> 4e-14 (step_underflow next, at t = 42.389 after a breakaway
      // at max |F| = mu_s (1 + 2e-6) under the nearly rotating force of map_elliptic).
      const Vec2 dF_in = dF - v0 - Vec2{sc.system.xi_x * acc.x, sc.system.xi_y * acc.y};
      const bool line_holds =
          straight_now &&
          std::abs(cross(e, dF_in)) <=
              straight * (norm(dF) + sp +
                          std::max(sc.system.xi_x, sc.system.xi_y) * (norm(acc) + norm(F_now)));
      const bool stiff_step =
          in_tail || (sp == 0.0 ? turning_start
                                : !(line_holds && !unfreeze) && sc.system.mu_k * dt > stiff * sp);
      // A straight step: v along F_in and F_in not turning (to round-off) at the step start. Its
      // friction direction is held at e (the law itself while the motion stays on the line):
      // taken as v/|v|, the round-off across the line would be a perpendicular mode relaxing at
      // mu_k/|v|, which explicit steps amplify once mu_k dt >> |v| (a start at |F_in| = mu_s
      // just above mu_k: 25 rejected steps down to dt = 5e-13 from rest, then spurious
      // reversals 2.7e-9 apart). Checked at the step end: a step that left the line is redone
      // without it.
      const bool straight_step = !stiff_step && !unfreeze && (sp == 0.0 || line_holds);
      if (!straight_step && (line.x != 0.0 || line.y != 0.0)) {
        sys.frozen = line = {};
        sys(x, a0, t); // (a0 of the law itself)
      }
      sys.frozen = straight_step ? e : Vec2{};
      unfreeze = false;
      bool to_end = dt == t_end_ - t;
      odeint::controlled_step_result res;
      // A stiff step in polar form (PolarSlipSystem) where the Cartesian one is held back by
      // Radau's iteration, not by the error: its predicted contraction mu_k h^3 w^2/|v| (w =
      // |F_in,perp|/|v|, the turning rate of e) above polar_contraction, on the slow motion
      // (w at most polar_turn times the turning rate of F_in's line, w_F: not the relaxation of
      // e onto F_in's line after a start, where w ~ 500 w_F on Fig. 6 and theta's steps fail),
      // away from rest and the tail (theta' ~ 1/s: there the speed falls to 0), the speed
      // falling within the step by at most half. Elsewhere the Cartesian steps as before: the
      // paper's scenes take the same steps (Figs. 6 and 8 bit for bit).
      const double w_turn = sp > 0.0 ? std::abs(cross(e, F_now)) / sp : 0.0;
      const double w_F = std::abs(cross(F_now, dF_in)) / dot(F_now, F_now);
      const bool polar = stiff_step && !in_tail && sp > stop_speed_limit() &&
                         -sdot * dt < 0.5 * sp &&
                         sc.system.mu_k * dt * dt * dt * w_turn * w_turn > polar_contraction * sp &&
                         w_turn <= polar_turn * w_F;
      if (stiff_step) {
        if (!last_stiff || polar != last_polar) {
          if (polar)
            pradau.reset();
          else
            radau.reset();
        }
        // While the speed grows, at most growth_fraction |v|/(d|v|/dt) (the counterpart of the
        // tail's cap): the relaxation rate mu_k/|v| falls within the step, and one Jacobian
        // serves all stages.
        if (sp > 0.0 && sdot > 0.0 && dt > growth_fraction * sp / sdot) {
          dt = growth_fraction * sp / sdot;
          to_end = false;
        }
        const double h = dt;
        bool ok;
        if (polar) {
          const State p = to_polar(x);
          State p1;
          ok = pradau.try_step(p, t, rate_to_polar(p, a0), p1, h, dt); // (a0 = f(x, t))
          if (ok) x1 = from_polar(p1);
        } else {
          ok = radau.try_step(x, t, a0, x1, h, dt); // a0 = f(x, t)
        }
        if (ok) t1 = t + h;
        res = ok ? odeint::success : odeint::fail;
        if (diag_ && ok) ++(in_tail ? diag_->tail_steps : diag_->stiff_steps);
      } else {
        res = stepper.try_step(sys, x, a0, t1, x1, dt); // a0 = f(x, t): rkf78's first stage
      }
      if (res == odeint::success) {
        last_stiff = stiff_step;
        last_polar = polar;
      }
      if (res == odeint::fail) {
        if (in_tail) ++tail_rejects;
        ++sol_.stats.rejected;
        dt_ = dt;
        if (underflow(t, dt)) return SlideEnd::failed;
        continue;
      }
      if (!finite(x1)) {
        rec_.fail(Status::non_finite, "non-finite state at t = " + std::to_string(t1));
        return SlideEnd::failed;
      }
      if (straight_step) {
        const Vec2 v1 = velocity(x1);
        const Vec2 F1 = exact::input_force(sc.system, sc.forcing.value(t1), position(x1), v1);
        if (std::abs(cross(sys.frozen, F1)) > straight_check * norm(F1)) {
          ++sol_.stats.rejected;
          unfreeze = true;
          line = {};
          continue;
        }
      }
      line = straight_step ? sys.frozen : Vec2{};
      // The signed surrogate v(t1).v_ref: a strict sign change means the step crossed a stop
      // (or turned by more than 90 degrees). Locate the root of v(tau).v_ref on the fresh single
      // step of length tau from (x, t) (TOMS 748, to ~1e-15 in tau); a stop if |v| there is at
      // round-off of the slide's speed, else a sharp turn: retry with a shorter step.
      std::optional<double> t_stop;
      State x_stop{};
      if (stiff_step && dot(velocity(x1), sys.v_ref) <= 0.0) { // a stop in a stiff step: shorter
        if (in_tail) ++tail_rejects;
        ++sol_.stats.rejected;
        dt_ = 0.5 * (t1 - t);
        if (underflow(t, dt_)) return SlideEnd::failed;
        continue;
      }
      if (dot(velocity(x1), sys.v_ref) <= 0.0) {
        const auto phi = [&](double tau) {
          State y;
          single.do_step(sys, x, a0, t, y, tau); // a0 = f(x, t)
          return dot(velocity(y), sys.v_ref);
        };
        const double h1 = t1 - t;
        const double f1 = phi(h1);
        const double f0 = sp > 0.0 ? sp * sp : 0.0;
        double tau = h1;
        if (f0 > 0.0 && f1 <= 0.0) tau = root_on(phi, 0.0, h1, f0, f1);
        single.do_step(sys, x, a0, t, x_stop, tau);
        if (f0 > 0.0 && f1 <= 0.0 && norm(velocity(x_stop)) <= stop_check * v_peak_) {
          t_stop = t + tau;
          if (diag_) ++diag_->stops;
        } else {
          ++sol_.stats.rejected;
          dt_ = 0.5 * (f0 > 0.0 && f1 <= 0.0 ? tau : h1);
          if (underflow(t, dt_)) return SlideEnd::failed;
          continue;
        }
      }
      if (!count_step(t_stop.value_or(t1))) return SlideEnd::failed;
      // Output: the grid times inside the step from fresh single steps from its start (rkf78, or
      // Radau IIA for a stiff step, on a copy of the system that counts its calls apart), then
      // the step's end; only where a sample is kept or streamed. Recording never shortens a
      // step: a stiff step once ended on the output grid in the recorded window (19.5 % more f
      // calls, the final state moved 4.5e-14, with --out).
      const double t_last = t_stop.value_or(t1);
      if (rec_.records(t_last) && next_output(t) * h_out_ < t_last) {
        out_sys.v_ref = sys.v_ref;
        out_sys.frozen = sys.frozen;
        for (double k = next_output(t); k * h_out_ < t_last; k += 1.0) {
          const double tk = k * h_out_;
          State y;
          if (!stiff_step) {
            single.do_step(out_sys, x, a0, t, y, tk - t); // a0 = f(x, t)
          } else if (polar) {
            const State p = to_polar(x);
            State py;
            if (!output_radau_step(out_pradau, p, t, rate_to_polar(p, a0), tk, py)) continue;
            y = from_polar(py);
          } else if (!output_radau_step(out_radau, x, t, a0, tk, y)) {
            continue; // (no converged step to tk: this grid time has no sample)
          }
          rec_.sample(Recorder::slip_sample(sc, tk, y, direction_of(velocity(y), e0)));
        }
      }
      if (t_stop) {
        if (*t_stop >= t_end_) { // (only when the stop falls within round-off of t_end)
          x = x_stop;
          t = t_end_;
          return SlideEnd::end;
        }
        // (last_direction_ stays that of the step start: v at the root is round-off)
        x = make_state(position(x_stop), {});
        t = *t_stop;
        dt_ = std::max(dt, h_out_ / 8.0);
        return SlideEnd::stop;
      }
      x = x1;
      t = to_end ? t_end_ : t1;
      dt_ = dt;
      if (rec_.records(t))
        rec_.sample(Recorder::slip_sample(sc, t, x, direction_of(velocity(x), e0)));
    }
    return SlideEnd::end;
  }

  // An extrapolated stop as accurate as the tolerance asks: its time and position errors within
  // stop_error_ (atol, at least 1e-14), and a stop the law allows. A turning stop ends with v
  // along F_in and |F_in| < mu_k (docs/physics.md, the exact law: in 2-D the speed reaches 0 in
  // finite time only there, or in a straight motion, which is located as a root instead), so
  // |F_in| may exceed mu_k at most by what it changes in the remaining tau, drift tau. Beyond
  // that the direction the estimate rests on is not the motion's: at speeds below atol it is
  // noise of the integration (after a breakaway at forcing 1e-9 above mu_s = (1 + 1e-9) mu_k,
  // rtol 1e-8: a spurious reversal at t = 5.8e-5 with |F_in| - mu_k = 6e-10).
  bool accurate(const exact::StopExtrapolation& stop) const {
    return stop.error_t <= stop_error_ && stop.error_q <= stop_error_ &&
           stop.excess < stop.drift * stop.tau;
  }

  // The speed below which an approach ends at its extrapolated stop whatever the estimate, when
  // the slide provably ends within the tolerance (ends_within_tolerance): round-off of the
  // slide's peak speed, or 10 atol (see approach()).
  double stop_speed_limit() const { return std::max(stop_speed * v_peak_, 10.0 * atol_); }

  // A slide at (t, x) that provably ends within the tolerance. With s = |v| and
  // m = mu_k - |F_in|: while |v| <= s, F_in = F - q - Xi v changes in tau by at most
  // |F'| tau + K tau^2/2 + s tau + 2 xi s (K = |F''|_max, forcing_curvature_bound; |q'| <= s;
  // |v(t') - v(t)| <= 2 s), so d|v|/dt = F_in.e - mu_k <= |F_in(t')| - mu_k <= -m' + D tau with
  // m' = m - 2 xi s and D = |F'| + s + K tau_z/2. Then |v| <= s - m' tau + D tau^2/2, which
  // reaches 0 before tau_z = 2 s/m' when m'^2 >= 2 D s: the slide stops within tau_z whatever
  // its direction (at speeds ~ atol the direction of v is noise of the integration), having
  // moved at most s tau_z = 2 s^2/m', which must be within stop_error_. Its extrapolated stop
  // time is then within tau_z (<= 20 atol/m' at s <= 10 atol) of the truth: no more than a
  // velocity error of 10 atol, which the tolerance admits, moves the stop by. Where |F_in| >=
  // mu_k the speed may grow again and the integration goes on: after a breakaway at forcing
  // 1e-9 above mu_s = (1 + 1e-9) mu_k the speed stays below atol for ~1e-5 of time, and stopping
  // there at 10 atol made a spurious reversal at t = 5e-6.
  bool ends_within_tolerance(double t, const State& x) const {
    const System& sy = scene_.system;
    const Vec2 v = velocity(x);
    const double s = norm(v);
    const Vec2 F_in = exact::input_force(sy, scene_.forcing.value(t), position(x), v);
    const double m = sy.mu_k - norm(F_in) - 2.0 * std::max(sy.xi_x, sy.xi_y) * s;
    if (!(m > 0.0)) return false;
    const double tau_z = 2.0 * s / m;
    const Vec2 dF = scene_.forcing.rate(t);
    const double Fp = norm(dF), K = curvature_bound_;
    double D = Fp + s + 0.5 * K * tau_z;
    // Sharper near a maximum of |F - q| (the breakaway threshold: F_in turns, its magnitude
    // barely changes): with G = F - q(t), |F_in(t')| <= |G(t')| + s tau + xi s and |G(t)| <=
    // |F_in(t)| + xi s, and |G(t')| - |G(t)| <= r tau + c tau^2/2 with r = G.F'/|G| and c =
    // (|F'| + K tau)^2/|G|_min + K (d^2|G|/dt^2 = (|G'|^2 - (G.G'/|G|)^2)/|G| + G.G''/|G|),
    // |G|_min >= |G| - |F'| tau - K tau^2/2: the same m', and D = max(r, 0) + s + c tau_z/2.
    // A micro-slide at max |F| = mu_s (1 + 1e-9), mu_s = mu_k (dphi 0.2838, mu/beta 1.4 of
    // map_elliptic) peaks at |v| = 1.2e-15 and decelerates at 2e-10: D = |F'| ~ 0.4 never proved
    // its stop (m^2 = 4e-20 against 2 D s = 1e-16), and the approach shrank its steps below the
    // round-off of t; with r ~ -1e-5 the bound holds at |v| ~ 1e-16.
    const Vec2 G = scene_.forcing.value(t) - position(x);
    const double g = norm(G), g_lo = g - Fp * tau_z - 0.5 * K * tau_z * tau_z;
    if (g_lo > 0.0) {
      const double c = (Fp + K * tau_z) * (Fp + K * tau_z) / g_lo + K;
      D = std::min(D, std::max(dot(G, dF) / g, 0.0) + s + 0.5 * c * tau_z);
    }
    return m * m >= 2.0 * D * s && s * tau_z <= stop_error_;
  }

  // Below stop_speed_limit() (10 atol, or round-off of the slide's peak speed) the direction
  // of v is noise of the integration (its velocity tolerance is atol, Radau's 0.2 rtol^0.8 atol
  // /rtol: 50 atol at rtol 1e-12), while the law relaxes it onto F_in's line within |v|/mu_k.
  // Where |F_in| > mu_k the speed then grows along F_in, whatever the noisy direction says:
  // v is put on F_in's line with its speed kept (a change of at most 2 |v|, 20 atol). Without
  // it, after a breakaway at max |F| = mu_s (1 + 1e-6), mu_s = mu_k (the rotating force at
  // dphi = pi/2 - 2e-6, |v| ~ 1e-16, |F_in| - mu_k = 2.6e-11), the noise gave d|v|/dt = -2e-10
  // ... -3e-3: the tail's steps (0.3 |v|/(-d|v|/dt)), or the stiff steps that reversed v, shrank
  // below the round-off of t (step_underflow).
  void on_force_line(double t, State& x) const {
    const Vec2 v = velocity(x);
    const double sp = norm(v);
    if (!(sp > 0.0) || sp > stop_speed_limit()) return;
    const Vec2 F_in = exact::input_force(scene_.system, scene_.forcing.value(t), position(x), v);
    const double f = norm(F_in);
    if (!(f > scene_.system.mu_k)) return;
    x[ivx] = sp * F_in.x / f;
    x[ivy] = sp * F_in.y / f;
  }

  // The end of a slide at an extrapolated stop from (x, t): the stop, or the end of the run
  // when that comes first (x then stays the moving state).
  SlideEnd stop_at(const exact::StopExtrapolation& stop, State& x, double& t) {
    if (t + stop.tau >= t_end_) {
      t = t_end_;
      return SlideEnd::end;
    }
    t += stop.tau;
    x = make_state(stop.q_stop, {});
    if (diag_) ++diag_->stops;
    dt_ = std::max(dt_, h_out_ / 8.0);
    return SlideEnd::stop;
  }

  // The approach phase in sigma. Ends at a stop (|v| below round-off of the slide's peak speed),
  // when the speed grows again, or at the end of the run.
  SlideEnd approach(State& x, double& t) {
    const Scene& sc = scene_;
    ApproachSystem sys{&sc, t, &sol_.stats.rhs_calls};
    auto stepper = odeint::controlled_runge_kutta<odeint::runge_kutta_fehlberg78<State5>>(
        odeint::default_error_checker<double, odeint::array_algebra, odeint::default_operations>(
            atol_, rtol_, 1.0, 1.0));
    odeint::runge_kutta_fehlberg78<State5> single;
    // The implicit sigma steps (Radau IIA, radau5.hpp, on the 5-D system): one stepper for the
    // approach, a second one, fresh each time, for the single steps that land on t_end.
    const auto rhs5 = [&sys](const State5& y, State5& dy, double s) { sys(y, dy, s); };
    const auto jac5 = [&sys](const State5& y, double s, double h, const State5& dy,
                             detail::MatN<5>& J) { ApproachJacobian{&sys}(y, s, h, dy, J); };
    detail::RadauStats radau_stats;
    detail::Radau5<decltype(rhs5), decltype(jac5), 5> radau(rhs5, jac5, rtol_, atol_, radau_stats);
    auto radau_single = radau;
    bool last_implicit = false;
    State5 u{0.0, x[ix], x[iy], x[ivx], x[ivy]};
    double sigma = 0.0;
    double dsigma = std::min(dt_, h_out_) / norm(velocity(x));
    // Declare the stop at round-off of the speed scale, or once |v| is within 10 atol, where the
    // slide provably ends within the tolerance (ends_within_tolerance): below that the
    // integration no longer resolves the velocity, its direction is noise (sin^2 of the angle to
    // F_in stays O(1e-2)) and the time-error test below can never pass (at rtol 1e-6 an
    // approach on Fig. 6 took 2e7 steps without ending). The stop time is then |v|/rate ~ 10
    // atol/rate from the last step: as accurate as the tolerance asked for.
    const double s_stop = stop_speed_limit();
    double s_entry = norm(velocity(x));
    if (diag_) ++diag_->approaches;
    const auto to_state = [](const State5& w) { return State{w[1], w[2], w[3], w[4]}; };
    while (true) {
      const double sp = std::hypot(u[3], u[4]);
      dsigma = std::min(dsigma, h_out_ / sp); // output spacing: dt = |v| dsigma <= h_out
      State5 f0;                              // f(u): both steppers' first stage
      sys(u, f0, sigma);
      // Implicit steps where the approach is stiff in sigma: the friction direction relaxes at
      // the rate mu_k per unit sigma, the speed falls at rate = mu_k - F_in.e = -(dv/dsigma .
      // v)/|v|^2, and explicit steps are held to ~ 4/mu_k by stability while the approach takes
      // ~ ln(|v|/|v|_stop)/rate: 4e6 rkf78 steps at rate = 1e-6 mu_k (forcing just above
      // breakaway, mu_s ~ mu_k: the deceleration ~ mu_k (mu_s/mu_k - 1) ... ). Radau IIA is
      // L-stable and its Newton iteration meets a smooth Jacobian here (no 1/|v|).
      const double rate0 = -(f0[3] * u[3] + f0[4] * u[4]) / (sp * sp);
      const bool implicit = sc.system.mu_k > sigma_stiff * std::abs(rate0);
      State5 u1;
      double s1 = sigma, ds = dsigma;
      odeint::controlled_step_result res;
      if (implicit) {
        if (!last_implicit) radau.reset();
        double h_next = ds;
        const bool ok = radau.try_step(u, sigma, f0, u1, ds, h_next);
        if (ok) s1 = sigma + ds;
        ds = h_next;
        res = ok ? odeint::success : odeint::fail;
      } else {
        res = stepper.try_step(sys, u, f0, s1, u1, ds);
      }
      if (res == odeint::success) last_implicit = implicit;
      if (res == odeint::fail) {
        ++sol_.stats.rejected;
        dsigma = ds;
        if (underflow(t, ds * sp)) return SlideEnd::failed; // (dt = |v| dsigma)
        continue;
      }
      if (!std::all_of(u1.begin(), u1.end(), [](double a) { return std::isfinite(a); })) {
        // A step far beyond rkf78's stability (|F_in| dsigma >> 1: the first step of an approach
        // entered at a small speed) overflows, and its NaN error estimate passes the controller:
        // a rejected step, halved.
        ++sol_.stats.rejected;
        dsigma = 0.5 * (s1 - sigma);
        if (underflow(t, dsigma * sp)) return SlideEnd::failed;
        continue;
      }
      if (sys.t_base + u1[0] >= t_end_) { // the run ends inside this step: land on t_end
        const double target = t_end_ - sys.t_base;
        bool single_failed = false;
        const auto step_of = [&](double d, State5& w) {
          if (!implicit) return single.do_step(sys, u, f0, sigma, w, d);
          double hn = d;
          radau_single.reset();
          if (!radau_single.try_step(u, sigma, f0, w, d, hn)) single_failed = true;
        };
        const auto g = [&](double d) {
          State5 w;
          step_of(d, w);
          return single_failed ? 1.0 : w[0] - target; // (a failed step: a root to its left)
        };
        const double d = root_on(g, 0.0, s1 - sigma, u[0] - target, u1[0] - target);
        step_of(d, u1);
        if (single_failed) { // (an implicit single step did not converge: a shorter step)
          ++sol_.stats.rejected;
          dsigma = 0.5 * (s1 - sigma);
          if (underflow(t, dsigma * sp)) return SlideEnd::failed;
          continue;
        }
        if (!count_step(t_end_)) return SlideEnd::failed;
        if (diag_) ++(implicit ? diag_->implicit_approach_steps : diag_->approach_steps);
        x = to_state(u1);
        t = t_end_;
        rec_.sample(Recorder::slip_sample(sc, t, x, direction_of(velocity(x), last_direction_)));
        return SlideEnd::end;
      }
      if (u1[3] * u[3] + u1[4] * u[4] <= 0.0) { // v never passes 0 in sigma: an inaccurate step
        ++sol_.stats.rejected;
        dsigma = 0.5 * (s1 - sigma);
        if (underflow(t, dsigma * sp)) return SlideEnd::failed;
        continue;
      }
      if (!count_step(sys.t_base + u1[0])) return SlideEnd::failed;
      if (diag_) ++(implicit ? diag_->implicit_approach_steps : diag_->approach_steps);
      u = u1;
      sigma = s1;
      dsigma = ds;
      x = to_state(u);
      t = sys.t_base + u[0];
      const Vec2 v = velocity(x);
      const double sp1 = norm(v);
      const Vec2 e = v / sp1;
      last_direction_ = e;
      const Vec2 F_in = exact::input_force(sc.system, sc.forcing.value(t), position(x), v);
      const double rate = sc.system.mu_k - dot(F_in, e); // -d|v|/dt
      s_entry = std::min(s_entry, sp1);
      // The stop by extrapolation (exact::extrapolate_stop) once it is as accurate as the
      // tolerance asks (time and position errors <= atol, at least 1e-14), or at the stop speed.
      const auto stop =
          rate > 0.0 ? exact::extrapolate_stop(sc, t, x, curvature_bound_) : std::nullopt;
      if (stop && (accurate(*stop) || (sp1 <= s_stop && ends_within_tolerance(t, x)))) {
        if (stop->tau > 0.0) rec_.sample(Recorder::slip_sample(sc, t, x, e));
        return stop_at(*stop, x, t);
      }
      if (rec_.records(t)) rec_.sample(Recorder::slip_sample(sc, t, x, e));
      if (rate < 0.0 && sp1 > 2.0 * s_entry) {
        // the speed grows again (a sharp turn, or a slow start): back to steps in t
        dt_ = std::max(sp1 * dsigma, 1e-6 * h_out_);
        return SlideEnd::end;
      }
    }
  }

  static constexpr double approach_factor = 4.0;
  // The polar stiff steps (slide(), PolarSlipSystem): where the Cartesian Radau iteration's
  // predicted contraction exceeds 1, and w <= 10 w_F. Measured (f calls, 40 periods, 1 - mu =
  // 1e-6 ... 1e-9 on the rotating force; the paper's scenes): with 1 and 2 or 10 the paper's
  // scenes take the steps they took; with 0 (polar wherever else allowed) Fig. 6 rtol 1e-8
  // 37 193 -> 43 588 and Fig. 8 rtol 1e-12 204 215 -> 212 642 (Fig. 7-left 70 626 -> 65 430),
  // the circles within 10 % of 1.
  static constexpr double polar_contraction = 1.0;
  static constexpr double polar_turn = 10.0;
  static constexpr double sigma_stiff = 50.0;
  // The tail's Radau steps: at most 0.3 of the predicted time to the stop, so that the friction
  // relaxation rate mu_k/|v| changes within a step by at most 1/0.7 (its simplified Newton
  // iteration uses one Jacobian); 0.2 and 0.5 measured within 2 % in f calls on Figs. 6, 7-left.
  static constexpr double tail_fraction = 0.3;
  // A stiff step while the speed grows: at most 0.5 |v|/(d|v|/dt), so |v| grows within it by
  // about 1.5x (2.25x in the start after a breakaway at |F_in| = mu_s = mu_k, where |v| ~ t^2).
  // Without it the controller's 8x proposals after an accepted step were rejected by Newton
  // (steps whose speed grew more than ~2x), 36 % of the stiff attempts on Fig. 7-left.
  // Measured (f calls): Fig. 7-left rtol 1e-9 33 190 -> 29 910, Fig. 6 rtol 1e-8 19 198 ->
  // 17 358; 0.3, 0.4 alike, 0.8 and 1.2 between.
  static constexpr double growth_fraction = 0.5;
  static constexpr int tail_budget = 4; // rejected tail steps in a slide before the sigma form
  // p = |F_in|/rate above which the tail is taken: below 2 the direction's deviation from the
  // line of F_in, ~ (t* - t)^p, has an unbounded second derivative at the stop, which the
  // collocation polynomials cannot follow (sigma turns it into an exponential). Measured on
  // Fig. 8 (p ~ 0.7 at some stops) at rtol 1e-12: 104 700 f calls with 2 (also with 3),
  // 127 731 without the condition, 110 690 before the tail; 1 ... 3 equal on Figs. 6, 7-left.
  static constexpr double tail_p = 2.0;
  static constexpr double stop_speed = 1e-14;       // relative to the slide's peak speed
  static constexpr double stop_check = 1e-6;        // |v| at a located root: a stop, not a turn
  static constexpr double stop_error_floor = 1e-14; // extrapolated stop: error bound at least
  static constexpr double stiff = 1.0;              // mu_k dt / |v| above this: Radau IIA
  static constexpr double straight = 1e-13;       // |sin(angle(v, F_in))| below: a straight motion
  static constexpr double straight_check = 1e-12; // ... and at a straight step's end

  const Scene& scene_;
  const SolveOptions& options_;
  exact::EventDiagnostics* diag_;
  Solution sol_;
  Recorder rec_;
  double t_end_, h_out_, rtol_, atol_;
  double dt_ = 0.0;
  double v_peak_ = 0.0;
  // The extrapolated stop's error bound: the absolute tolerance (t and the state are both
  // dimensionless), at least stop_error_floor.
  double stop_error_ = std::max(stop_error_floor, atol_);
  double curvature_bound_ = exact::forcing_curvature_bound(scene_.forcing); // (of the scene)

  Vec2 last_direction_{};
};

} // namespace

Solution solve_exact_event(const Scene& scene, const SolveOptions& options) {
  return EventSolver(scene, options, nullptr).run();
}

namespace exact {
Solution solve_exact_event(const Scene& scene, const SolveOptions& options,
                           EventDiagnostics& diag) {
  diag = {};
  return EventSolver(scene, options, &diag).run();
}
} // namespace exact

} // namespace coulomb2d
