// The exact friction law read from the motion (motion_law.hpp).
#include "motion_law.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <stdexcept>

#include "coulomb2d/solve.hpp"

namespace coulomb2d::repro {

namespace {

constexpr double eps = std::numeric_limits<double>::epsilon();

double axis_value(const AxisForcing& a, double t) {
  double F = 0.0;
  for (const Harmonic& h : a.harmonics()) F += h.beta * std::cos(h.Omega * t + h.phi);
  if (a.series()) F += a.series()->value(t);
  return F;
}

double axis_rate_bound(const AxisForcing& a) {
  double r = 0.0;
  for (const Harmonic& h : a.harmonics()) r += std::abs(h.beta * h.Omega);
  if (const Series* s = a.series()) {
    const auto& t = s->times();
    const auto& F = s->values();
    for (std::size_t i = 0; i + 1 < t.size(); ++i)
      if (t[i + 1] > t[i]) r = std::max(r, std::abs(F[i + 1] - F[i]) / (t[i + 1] - t[i]));
  }
  return r;
}

double axis_bound(const AxisForcing& a) {
  double r = 0.0;
  for (const Harmonic& h : a.harmonics()) r += std::abs(h.beta);
  if (a.series()) r += a.series()->amplitude_bound();
  return r;
}

// The axis forcing seen from t0 over [0, duration]. A series is cut to its knots within 100 knot
// spacings of that span (a natural cubic spline's end condition reaches in by a factor
// (2 - sqrt 3) ~ 0.27 per knot: 0.27^100, nothing), so that a restart does not carry the whole
// series.
AxisForcing shifted(const AxisForcing& a, double t0, double duration) {
  std::vector<Harmonic> hs = a.harmonics();
  for (Harmonic& h : hs) h.phi = std::fmod(h.phi + h.Omega * t0, 2.0 * std::numbers::pi);
  std::shared_ptr<const Series> ser;
  if (const Series* s = a.series()) {
    const auto& T = s->times();
    const auto& F = s->values();
    const double margin = 100.0 * s->min_spacing();
    std::vector<double> t, v;
    for (std::size_t i = 0; i < T.size(); ++i)
      if (T[i] >= t0 - margin && T[i] <= t0 + duration + margin) {
        t.push_back(T[i] - t0);
        v.push_back(F[i]);
      }
    if (t.size() < 4) { // the span is near an end of a short series: keep it whole
      t = T;
      v = F;
      for (double& x : t) x -= t0;
    }
    ser = std::make_shared<const Series>(std::move(t), std::move(v), s->interpolation());
  }
  return AxisForcing(std::move(hs), std::move(ser));
}

} // namespace

Vec2 forcing_here(const Scene& s, double t) {
  return {axis_value(s.forcing.x, t), axis_value(s.forcing.y, t)};
}

Scene restarted(const Scene& s, double t0, const State& start, double duration) {
  Scene r = s;
  r.forcing.x = shifted(s.forcing.x, t0, duration);
  r.forcing.y = shifted(s.forcing.y, t0, duration);
  r.start = start;
  r.run.duration = duration;
  r.run.period = duration;
  return r;
}

Solution solve_with(const std::string& solver, const Scene& s) {
  if (solver == "exact/event-2d") return solve_exact_event(s, {});
  if (solver == "exact/analytic-1d") return solve_exact_analytic_1d(s, {});
  throw std::invalid_argument("motion_law: no restart for solver " + solver);
}

MotionLaw motion_law(const Scene& scene, const Solution& sol, Interval w, int max_probes) {
  MotionLaw m;
  const System& sys = scene.system;
  const double mu_s = sys.mu_s, mu_k = sys.mu_k;
  auto F_in = [&](const Scene& sc, double t, const State& x) {
    const Vec2 F = forcing_here(sc, t);
    return Vec2{F.x - sys.xi_x * x[ivx] - x[ix], F.y - sys.xi_y * x[ivy] - x[iy]};
  };

  // ---- sticks
  const double rate =
      std::hypot(axis_rate_bound(scene.forcing.x), axis_rate_bound(scene.forcing.y));
  const double Fmax = std::hypot(axis_bound(scene.forcing.x), axis_bound(scene.forcing.y));
  double qmax = 0.0;
  for (const Sample& x : sol.samples) qmax = std::max(qmax, norm(position(x.state)));
  m.event_force_tolerance =
      rate * (1e-14 + 4.0 * eps * std::max(1.0, sol.t_end)) + 8.0 * eps * (Fmax + qmax);
  double motion = 0.0, excess = -INFINITY, brk = 0.0, stop = -INFINITY;
  for (const StickInterval& k : sol.stick_intervals) {
    if (k.end < w.begin || k.begin > w.end) continue;
    ++m.stick_intervals;
    for (const Sample& x : sol.samples)
      if (x.t >= k.begin && x.t <= k.end)
        motion = std::max(motion, norm(position(x.state) - k.position) + norm(velocity(x.state)));
    auto g = [&](double t) { return norm(forcing_here(scene, t) - k.position) - mu_s; };
    constexpr int n = 256;
    for (int j = 0; j <= n; ++j) excess = std::max(excess, g(k.begin + (k.end - k.begin) * j / n));
    stop = std::max(stop, g(k.begin));
    if (k.end < sol.t_end) { // the run goes on: the interval ends at a breakaway
      ++m.breakaways;
      brk = std::max(brk, std::abs(g(k.end)));
    }
  }
  if (m.stick_intervals > 0) {
    m.stuck_motion = motion;
    m.stuck_excess = excess;
    m.stop_excess = stop;
  }
  if (m.breakaways > 0) m.breakaway_dev = brk;

  // ---- slides: candidate start samples (sliding, inside the window, not at a switch)
  const double T = w.length();
  m.h = std::ldexp(1.0, -10) * std::min(1.0, T / (2.0 * std::numbers::pi)); // ~1e-3 of a period
  const double span = 8.0 * m.h;
  double v_peak = 0.0;
  std::vector<std::size_t> cand;
  const auto& S = sol.samples;
  for (std::size_t i = 0; i < S.size(); ++i) {
    if (S[i].t < w.begin || S[i].t + span > w.end) continue;
    v_peak = std::max(v_peak, norm(velocity(S[i].state)));
    const bool at_switch =
        (i > 0 && S[i - 1].t == S[i].t) || (i + 1 < S.size() && S[i + 1].t == S[i].t);
    if (at_switch || norm(velocity(S[i].state)) == 0.0) continue;
    bool event_near = false;
    for (const Event& e : sol.events)
      event_near = event_near || (e.t >= S[i].t && e.t <= S[i].t + span);
    if (!event_near) cand.push_back(i);
  }
  if (cand.empty()) return m;
  const std::size_t stride = std::max<std::size_t>(1, cand.size() / max_probes);
  double dev = 0.0, mag = 0.0, ang = 0.0, err = 0.0, ratio = 0.0;
  for (std::size_t c = 0; c < cand.size() && m.probes < max_probes; c += stride) {
    const Sample& s0 = S[cand[c]];
    // The step. The friction direction relaxes at the rate mu_k/|v|, so the stencil must be
    // short against |v|/mu_k: with r = h mu_k/|v| the five-point truncation is ~ mu_k r^4/30,
    // the round-off 6 eps |v|/h = 6 eps mu_k/r, and the solver's own single steps of up to 8h
    // (rkf78, local error ~ (8r)^9 |v|) add noise that differs between the restarts. r = 1.5e-3
    // keeps the first and the last below 1e-13 mu_k; round-off then dominates (~1e-12 mu_k).
    // Slides slower than 0.1 of the window's peak speed are left out (near a stop the direction
    // turns so fast that r would need h ~ 1e-6; the sticks' checks and the event times cover
    // the stops).
    const double speed0 = norm(velocity(s0.state));
    if (speed0 < 0.1 * v_peak) continue;
    const double h = std::min(m.h, 1.5e-3 * speed0 / std::max(mu_k, 1e-300));
    State v[9];
    v[0] = s0.state;
    bool clean = true;
    Scene base = restarted(scene, s0.t, s0.state, 8 * h);
    for (int k = 1; k <= 8 && clean; ++k) {
      base.run.duration = base.run.period = k * h;
      const Solution r = solve_with(sol.solver, base);
      clean = r.ok() && r.stats.events == 0 && !r.samples.empty() && r.samples.back().t == k * h;
      if (clean) v[k] = r.samples.back().state;
    }
    if (!clean) {
      ++m.probes_skipped;
      continue;
    }
    double vmax = 0.0;
    for (const State& x : v) vmax = std::max(vmax, norm(velocity(x)));
    auto diff = [&](int i, double step, int a1, int b1, int a2, int b2) {
      return (8.0 * (v[a1][i] - v[b1][i]) - (v[a2][i] - v[b2][i])) / (12.0 * step);
    };
    const Vec2 a_h{diff(ivx, h, 5, 3, 6, 2), diff(ivy, h, 5, 3, 6, 2)};
    const Vec2 a_2h{diff(ivx, 2 * h, 6, 2, 8, 0), diff(ivy, 2 * h, 6, 2, 8, 0)};
    const double e = norm(a_h - a_2h) + 1.5 * 4.0 * eps * vmax / h;
    const Vec2 Fmu = F_in(base, 4 * h, v[4]) - a_h;
    const Vec2 vc = velocity(v[4]);
    const Vec2 law = mu_k * (vc / norm(vc));
    dev = std::max(dev, norm(Fmu - law));
    mag = std::max(mag, std::abs(norm(Fmu) - mu_k));
    ang = std::max(ang, std::abs(std::atan2(vc.x * Fmu.y - vc.y * Fmu.x, dot(vc, Fmu))));
    err = std::max(err, e);
    ratio = std::max(ratio, norm(Fmu - law) / e);
    ++m.probes;
  }
  if (m.probes > 0) {
    m.slide_dev = dev;
    m.slide_magnitude_dev = mag;
    m.slide_angle_dev = ang;
    m.difference_error = err;
    m.slide_ratio = ratio;
  }
  return m;
}

} // namespace coulomb2d::repro
