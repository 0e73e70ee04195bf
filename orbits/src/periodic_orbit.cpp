// periodic_orbit(): Newton's method on P(s) - s, the Floquet multipliers and the orbit's
// description (periodic_orbit.hpp).
#include "coulomb2d/orbits/periodic_orbit.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "coulomb2d/analysis.hpp"
#include "coulomb2d/energy.hpp"
#include "coulomb2d/solve.hpp"
#include "coulomb2d/trajectory.hpp"

namespace coulomb2d::orbits {

namespace {

double norm4(const State& s) {
  return std::sqrt(s[0] * s[0] + s[1] * s[1] + s[2] * s[2] + s[3] * s[3]);
}
State minus(const State& a, const State& b) {
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2], a[3] - b[3]};
}

/// The unknowns of Newton's iteration: the full state, or (z, z') on the line d.
struct Unknowns {
  std::optional<Vec2> line;
  int n() const { return line ? 2 : 4; }
  Eigen::Vector4d pack(const State& s) const {
    Eigen::Vector4d u = Eigen::Vector4d::Zero();
    if (line) {
      u[0] = dot(*line, position(s));
      u[1] = dot(*line, velocity(s));
    } else {
      u << s[0], s[1], s[2], s[3];
    }
    return u;
  }
  State unpack(const Eigen::Vector4d& u) const {
    if (line) return make_state(u[0] * *line, u[1] * *line);
    return {u[0], u[1], u[2], u[3]};
  }
  Eigen::Matrix4d jacobian(const PeriodMapResult& r) const {
    Eigen::Matrix4d M = Eigen::Matrix4d::Zero();
    if (line) {
      M(0, 0) = r.inline_block[0][0];
      M(0, 1) = r.inline_block[0][1];
      M(1, 0) = r.inline_block[1][0];
      M(1, 1) = r.inline_block[1][1];
    } else {
      for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) M(i, j) = r.jacobian[i][j];
    }
    return M;
  }
};

/// The slides of [w0, w0 + L] between the stick intervals: the midpoint of the longest, or
/// nullopt when the whole window is stuck.
std::optional<double> longest_slide_middle(const std::vector<StickInterval>& sticks, double w0,
                                           double L) {
  std::vector<std::pair<double, double>> stuck;
  for (const StickInterval& k : sticks) {
    const double a = std::max(k.begin, w0), b = std::min(k.end, w0 + L);
    if (b > a) stuck.emplace_back(a, b);
  }
  std::sort(stuck.begin(), stuck.end());
  double best = 0.0, mid = 0.0, at = w0;
  for (const auto& [a, b] : stuck) {
    if (a - at > best) {
      best = a - at;
      mid = 0.5 * (a + at);
    }
    at = std::max(at, b);
  }
  if (w0 + L - at > best) {
    best = w0 + L - at;
    mid = 0.5 * (at + w0 + L);
  }
  if (!(best > 0.0)) return std::nullopt;
  return mid;
}

class OrbitSolver {
public:
  OrbitSolver(const Scene& scene, const OrbitOptions& o) : scene_(scene), o_(o) {}

  PeriodicOrbit run() {
    out_.model = scene_.run.model;
    out_.multiple = o_.multiple;
    out_.stability_margin = o_.stability_margin;
    if (!scene_.forcing.harmonic_only())
      return fail("orbits need harmonic forcing (a time series has no period map here)");
    const auto T = statistics_period(scene_);
    if (!T) return fail("the scene's forcing has no common period (orbits need one)");
    if (o_.multiple < 1 || o_.multiple > 1000) return fail("multiple must be 1 ... 1000");
    Tk_ = *T * o_.multiple;
    out_.period = Tk_;
    rtol_ = o_.rtol.value_or(effective_rtol(scene_.run));
    atol_ = o_.atol.value_or(o_.rtol ? rtol_ / 100.0 : effective_atol(scene_.run));
    map_options_.rtol = rtol_;
    map_options_.atol = atol_;
    if (scene_.run.model == Model::exact) unknowns_.line = collinear_direction(scene_);

    // Newton's start: the guess, or the last period of a marching run
    State s0{};
    double t_s = o_.section_time.value_or(0.0);
    if (o_.initial_guess) {
      s0 = *o_.initial_guess;
      if (unknowns_.line) s0 = unknowns_.unpack(unknowns_.pack(s0));
    } else {
      Scene warm = scene_;
      const double periods = std::max(1.0, std::ceil(o_.warmup_periods));
      warm.run.duration = periods * Tk_;
      SolveOptions so;
      so.record_from = (periods - 1.0) * Tk_;
      const Solution sol = solve(warm, so);
      out_.stats.rhs_calls += sol.stats.rhs_calls;
      out_.stats.warmup_periods = periods;
      out_.stats.periods_integrated += periods;
      if (!sol.ok())
        return fail("the marching run: " + std::string(to_string(sol.status)) + " " + sol.message);
      const double tw = sol.t_end;
      if (o_.section_time) {
        s0 = interpolate(sol, tw - Tk_ + t_s);
      } else {
        s0 = sol.samples.back().state;
        if (scene_.run.model == Model::exact && norm(velocity(s0)) == 0.0) {
          const auto mid = longest_slide_middle(sol.stick_intervals, tw - Tk_, Tk_);
          if (!mid) return rest_orbit(s0);
          t_s = std::fmod(*mid - (tw - Tk_), Tk_);
          s0 = interpolate(sol, *mid);
        }
      }
      if (unknowns_.line) s0 = unknowns_.unpack(unknowns_.pack(s0));
    }
    if (!(t_s >= 0.0 && t_s < Tk_)) return fail("section_time must be in [0, k T)");
    t_s_ = t_s;
    return newton(s0);
  }

private:
  PeriodicOrbit fail(const std::string& why) {
    out_.status = OrbitStatus::failed;
    out_.converged = false;
    out_.message = why;
    return std::move(out_);
  }

  PeriodMapResult map(const State& s, bool jac) {
    PeriodMapOptions po = map_options_;
    po.jacobian = jac;
    PeriodMapResult r = period_map(scene_, t_s_, s, Tk_, po);
    out_.stats.rhs_calls += r.stats.rhs_calls;
    out_.stats.periods_integrated += 1.0;
    ++out_.stats.map_evaluations;
    return r;
  }

  double tolerance(const State& s) const {
    // P's own error is ~ rtol (1 + |s|) (the orbit integrator against the scene's solver,
    // tests/orbits): a smaller residual does not make s* more accurate.
    return o_.residual_tolerance > 0.0 ? o_.residual_tolerance : rtol_ * (1.0 + norm4(s));
  }

  PeriodicOrbit newton(State s) {
    const Unknowns& U = unknowns_;
    const int n = U.n();
    PeriodMapResult r = o_.initial_map && o_.initial_guess && s == *o_.initial_guess
                            ? *o_.initial_map
                            : map(s, true);
    if (!r.ok) return fail("the period map: " + r.message);
    double res = norm4(minus(r.state, s));
    int it = 0;
    // Divergence guard: where no periodic orbit exists (undamped resonance: the amplitude grows by
    // a fixed amount per cycle, so P(s) - s tends to a constant), Newton's iterates run away until
    // the relative tolerance rtol (1 + |s|) accepts the constant drift as a residual. An iterate
    // more than 1e3 times the start's size is therefore called a divergence, not an orbit.
    const double start_size = 1.0 + norm4(s);
    bool converged = res <= tolerance(s);
    while (!converged && it < o_.max_iterations) {
      if (1.0 + norm4(s) > 1e3 * start_size) {
        out_.newton_iterations = it;
        out_.residual = res;
        return finish(s, r, false,
                      "Newton diverged: |s| grew from " + std::to_string(start_size - 1.0) +
                          " to " + std::to_string(norm4(s)) +
                          " (more than 1e3 times its start); no periodic orbit was found");
      }
      ++it;
      const Eigen::Matrix4d M = U.jacobian(r);
      const Eigen::Vector4d F = U.pack(r.state) - U.pack(s);
      Eigen::MatrixXd A = M.topLeftCorner(n, n) - Eigen::MatrixXd::Identity(n, n);
      const Eigen::VectorXd step = A.colPivHouseholderQr().solve(-F.head(n));
      // damped: the full step, else halved until the residual falls; else one marching step
      bool accepted = false;
      double lambda = 1.0;
      for (int k = 0; k < 8 && step.allFinite(); ++k, lambda *= 0.5) {
        Eigen::Vector4d u = U.pack(s);
        u.head(n) += lambda * step;
        const State s1 = U.unpack(u);
        PeriodMapResult r1 = map(s1, true);
        if (!r1.ok) continue;
        const double res1 = norm4(minus(r1.state, s1));
        if (res1 < (1.0 - 1e-4 * lambda) * res) {
          s = s1;
          r = std::move(r1);
          res = res1;
          accepted = true;
          break;
        }
      }
      if (!accepted) { // a marching step s <- P(s)
        const State s1 = U.line ? U.unpack(U.pack(r.state)) : r.state;
        PeriodMapResult r1 = map(s1, true);
        if (!r1.ok) return fail("the period map: " + r1.message);
        const double res1 = norm4(minus(r1.state, s1));
        if (!(res1 < res)) {
          out_.newton_iterations = it;
          out_.residual = res;
          return finish(s, r, false,
                        "Newton stalled at residual " + std::to_string(res) + " (tolerance " +
                            std::to_string(tolerance(s)) + ")");
        }
        s = s1;
        r = std::move(r1);
        res = res1;
      }
      converged = res <= tolerance(s) && 1.0 + norm4(s) <= 1e3 * start_size;
    }
    out_.newton_iterations = it;
    out_.residual = res;
    if (!converged)
      return finish(s, r, false,
                    "no convergence in " + std::to_string(it) + " iterations: residual " +
                        std::to_string(res) + " (tolerance " + std::to_string(tolerance(s)) + ")");
    return finish(s, r, true, "");
  }

  void multipliers_from(const PeriodMapResult& r) {
    out_.monodromy = r.jacobian;
    out_.differentiable = r.differentiable;
    out_.differentiable_reason = r.reason;
    if (unknowns_.line) {
      out_.line = unknowns_.line;
      out_.inline_block = r.inline_block;
      out_.inline_multipliers = eigenvalues2(r.inline_block);
      out_.multipliers = out_.inline_multipliers;
    } else {
      out_.multipliers = floquet_multipliers(r.jacobian);
    }
    out_.spectral_radius = out_.multipliers.empty() ? 0.0 : std::abs(out_.multipliers.front());
    out_.stable = !out_.multipliers.empty() && out_.spectral_radius < 1.0 - o_.stability_margin;
    out_.critical = critical_kind(out_.multipliers, o_.near_unit_circle);
  }

  PeriodicOrbit finish(const State& s, const PeriodMapResult& r, bool converged,
                       const std::string& why) {
    out_.converged = converged;
    out_.status = converged ? OrbitStatus::converged : OrbitStatus::not_converged;
    out_.message = why;
    out_.solver = r.solver;
    out_.section_time = t_s_;
    out_.section_state = s;
    out_.residual_tolerance = tolerance(s);
    multipliers_from(r);
    if (out_.multipliers.empty()) { // (eig refuses a non-finite matrix)
      out_.converged = false;
      out_.status = OrbitStatus::failed;
      out_.message = "the monodromy matrix is not finite";
    }
    // the state at the window start t0 = 0 (mod k T)
    State x0 = s;
    if (t_s_ > 0.0) {
      PeriodMapOptions po = map_options_;
      po.jacobian = false;
      const PeriodMapResult to0 = period_map(scene_, t_s_, s, Tk_ - t_s_, po);
      out_.stats.rhs_calls += to0.stats.rhs_calls;
      out_.stats.periods_integrated += (Tk_ - t_s_) / Tk_;
      if (!to0.ok) return fail("the flow to the window start: " + to0.message);
      x0 = to0.state;
    }
    out_.fixed_point = x0;
    describe(x0);
    if (unknowns_.line && converged) probe_transverse(s);
    return std::move(out_);
  }

  // The stops of one period of the orbit. The analysis counts the stick intervals that begin in
  // (t0, t0 + kT) of the one-period record from x0; on a periodic orbit a stop within the
  // integration's error of t0 shows at both ends of that record (counted twice) or, when x0 is
  // stuck, at neither (the record's last stop pushed past its end: counted none). A stop that
  // begins within 1e-8 kT of t0 and another within 1e-8 kT of t0 + kT are one stop; a record
  // that starts stuck and ends sliding lost its last stop to the end.
  double stops_once(const Analysis& an, double t0) const {
    double n = an.stops_in_window;
    if (!std::isfinite(n)) return an.stops_per_period;
    const double tol = 1e-8 * Tk_, t1 = t0 + Tk_;
    bool near_start = false, near_end = false, start_stuck = false, end_stuck = false;
    for (const StickInterval& k : an.stick_intervals) {
      if (k.begin <= t0) start_stuck = true;
      if (k.begin > t0 && k.begin <= t0 + tol) near_start = true;
      if (k.begin >= t1 - tol && k.begin < t1) near_end = true;
      if (k.end >= t1) end_stuck = true;
    }
    if (near_start && near_end) n -= 1.0;
    if (start_stuck && !end_stuck) n += 1.0;
    return n;
  }

  // The orbit over one period from t0 with the scene's own solver: samples, analysis, energy.
  void describe(const State& x0) {
    Scene orb = scene_;
    orb.start = x0;
    orb.run.duration = Tk_;
    orb.run.period = Tk_;
    const Solution sol = solve(orb);
    out_.stats.rhs_calls += sol.stats.rhs_calls;
    out_.stats.periods_integrated += 1.0;
    if (!sol.ok() || sol.samples.empty()) {
      out_.residual_solver = std::numeric_limits<double>::quiet_NaN();
      return;
    }
    out_.residual_solver = norm4(minus(sol.samples.back().state, x0));
    AnalysisOptions ao;
    ao.shape = false; // the orbit class is not part of an orbit's description
    const Analysis an = analyse(orb, sol, ao);
    out_.stops_per_period = stops_once(an, sol.t_begin);
    out_.stick_fraction = an.stick_fraction;
    out_.max_abs_x = an.max_abs_x;
    out_.max_abs_y = an.max_abs_y;
    out_.max_radius = an.max_radius;
    out_.full_stop = false;
    for (const StickInterval& k : an.stick_intervals)
      if (k.end > k.begin) out_.full_stop = true;
    out_.stick_intervals = sol.stick_intervals;
    out_.events = sol.events;
    out_.energy = energy_balance(orb, sol, 0.0, Tk_);
    out_.dissipation_per_period = out_.energy.friction;
    if (o_.samples) out_.samples = sol.samples;
  }

  // A line orbit's transverse behaviour: P of the 2-D exact law (this library's 2-D flow, which
  // resolves the turn of a nearly collinear approach at any speed in sigma) at perturbed states.
  void probe_transverse(const State& s) {
    if (o_.transverse_sizes.empty()) {
      out_.differentiable_reason += "; not probed sideways (transverse probes off): `stable` is "
                                    "the in-line verdict alone";
      return;
    }
    const Vec2 d = *unknowns_.line, nrm{-d.y, d.x};
    PeriodMapOptions po = map_options_;
    po.jacobian = false;
    bool continuous = true;
    for (const double h : o_.transverse_sizes) {
      TransverseProbe p;
      p.size = h;
      for (int col = 0; col < 2; ++col) {
        State x = s;
        const int base = col == 0 ? 0 : 2; // position or velocity
        x[base] += h * nrm.x;
        x[base + 1] += h * nrm.y;
        const PeriodMapResult r = detail_flow_2d(x, po);
        out_.stats.rhs_calls += r.stats.rhs_calls;
        out_.stats.periods_integrated += 1.0;
        if (!r.ok) { // unknown at this size, not evidence of a discontinuity
          p.displacement = std::numeric_limits<double>::quiet_NaN();
          p.ok = false;
          p.message = r.message;
          continue;
        }
        const State e = minus(r.state, s);
        p.block[0][col] = (nrm.x * e[0] + nrm.y * e[1]) / h;
        p.block[1][col] = (nrm.x * e[2] + nrm.y * e[3]) / h;
        p.inline_drift = std::max(p.inline_drift,
                                  std::hypot(d.x * e[0] + d.y * e[1], d.x * e[2] + d.y * e[3]) / h);
        p.displacement = std::max(p.displacement, norm4(e));
      }
      const auto mu = p.ok ? eigenvalues2(p.block) : std::vector<std::complex<double>>{};
      p.growth = mu.empty() ? std::numeric_limits<double>::quiet_NaN() : std::abs(mu.front());
      out_.transverse.push_back(p);
    }
    // P continuous across the line: the displacement shrinks with the perturbation (at the
    // smallest size at most 1e3 times it; a stop on the line with mu_k < |F_in| < mu_s becomes a
    // turn-around without a stick off the line, a jump of O(1) whatever the size)
    // Judged at the smallest size whose flows integrated; a failed probe is reported as such.
    const TransverseProbe* smallest = nullptr;
    bool all_ok = true;
    for (const TransverseProbe& p : out_.transverse) {
      all_ok = all_ok && p.ok;
      if (p.ok && (!smallest || p.size < smallest->size)) smallest = &p;
    }
    if (!out_.transverse.empty()) {
      continuous = smallest && smallest->displacement <= 1e3 * smallest->size;
      out_.transverse_continuous = continuous;
      std::string m = "; measured transverse growth (the 2-D flow):";
      char buf[96];
      for (const auto& p : out_.transverse) {
        if (p.ok)
          std::snprintf(buf, sizeof buf, " %.6g at size %.0e (displacement %.2g),", p.growth,
                        p.size, p.displacement);
        else
          std::snprintf(buf, sizeof buf, " not measured at size %.0e (a flow failed),", p.size);
        m += buf;
      }
      m.pop_back();
      for (const auto& p : out_.transverse)
        if (!p.ok) {
          std::snprintf(buf, sizeof buf, "; at size %.0e the perturbed flow failed: ", p.size);
          m += buf + p.message;
        }
      if (!smallest)
        m += "; no transverse probe integrated: continuity across the line is not known";
      else if (!continuous)
        m += "; P is discontinuous across the line: a transverse perturbation of any size moves "
             "the state by O(1) after one period (a stop on the line does not stick off it)";
      if (!all_ok) m += "; stability in 2-D is not asserted while a probe failed";
      out_.differentiable_reason += m;
    }
    // stable in 2-D only if every probe integrated, P is continuous across the line and the
    // measured transverse growth is below 1 at every size as well
    bool transverse_ok = continuous && all_ok;
    for (const auto& p : out_.transverse)
      transverse_ok = transverse_ok && p.ok && p.growth < 1.0 - o_.stability_margin;
    out_.stable = out_.stable && transverse_ok;
  }

  // The 2-D exact flow of one period from the section (off the line: not the line flow).
  PeriodMapResult detail_flow_2d(const State& x, const PeriodMapOptions& po) const {
    return period_map(scene_, t_s_, x, Tk_, po); // x is off the line: the 2-D flow
  }

  // A rest orbit: the whole period stuck at q (the map at a stuck state, period_map.hpp).
  PeriodicOrbit rest_orbit(const State& s) {
    t_s_ = 0.0;
    PeriodMapResult r = map(s, true);
    if (!r.ok) return fail("the period map: " + r.message);
    out_.residual = norm4(minus(r.state, s));
    out_.newton_iterations = 0;
    const bool conv = out_.residual <= tolerance(s);
    PeriodicOrbit o = finish(s, r, conv, conv ? "" : "the rest state moved over a period");
    // every nearby rest position is a fixed point too: neutral, not asymptotically stable
    o.critical = CriticalKind::neutral;
    o.stable = false;
    const Vec2 F_in = scene_.forcing.value(0.0) - position(s);
    const double f = norm(F_in);
    o.differentiable = f < scene_.system.mu_k;
    o.differentiable_reason =
        o.differentiable
            ? "a rest orbit: nearby rest positions are fixed points (multipliers 1, 1: neutral); "
              "a small velocity at t0 ends in a turning stop after a displacement O(|v|^2) "
              "(multipliers 0, 0) since |F_in(t0)| < mu_k"
            : "a rest orbit with mu_k <= |F_in(t0)| < mu_s: a small velocity at t0 slides away "
              "(the map is not continuous in the velocity)";
    return o;
  }

  const Scene& scene_;
  const OrbitOptions& o_;
  PeriodicOrbit out_;
  Unknowns unknowns_;
  PeriodMapOptions map_options_;
  double Tk_ = 0.0, t_s_ = 0.0, rtol_ = 0.0, atol_ = 0.0;
};

} // namespace

PeriodicOrbit periodic_orbit(const Scene& scene, const OrbitOptions& options) {
  try {
    return OrbitSolver(scene, options).run();
  } catch (const SceneError& e) {
    // A run refused its scene: for a valid scene, a state Newton produced (an iterate past the
    // solver's bounds); the orbit was not found, and the header promises no throw.
    PeriodicOrbit failed;
    failed.status = OrbitStatus::failed;
    failed.converged = false;
    failed.message = std::string("a run refused its scene or state: ") + e.what();
    return failed;
  }
}

} // namespace coulomb2d::orbits
