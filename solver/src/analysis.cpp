// The analysis of the last statistics period of a run (analysis.hpp).
#include "coulomb2d/analysis.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <numbers>
#include <string>

#include "coulomb2d/trajectory.hpp"

namespace coulomb2d {

namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

// Bisection for the root of g on [a, b] with g(a), g(b) of opposite signs (or one zero).
double bisect(const std::function<double(double)>& g, double a, double b, double ga) {
  for (int k = 0; k < 100 && b - a > 4 * std::numeric_limits<double>::epsilon() * std::abs(b);
       ++k) {
    const double m = 0.5 * (a + b);
    const double gm = g(m);
    if ((gm <= 0) == (ga <= 0)) {
      a = m;
      ga = gm;
    } else {
      b = m;
    }
  }
  return 0.5 * (a + b);
}

// The sample intervals [i, i+1] of positive length that meet the window.
template <class F> void for_each_interval(const Solution& sol, Interval w, F&& f) {
  const auto& s = sol.samples;
  for (std::size_t i = 0; i + 1 < s.size(); ++i) {
    if (s[i + 1].t <= w.begin || s[i].t >= w.end || s[i + 1].t <= s[i].t) continue;
    f(s[i], s[i + 1], std::max(s[i].t, w.begin), std::min(s[i + 1].t, w.end));
  }
}

// max |q_k| over the window: at the window ends and at every zero of q_k' (dense output).
double max_abs_coordinate(const Solution& sol, Interval w, int k) {
  double m = 0.0;
  for_each_interval(sol, w, [&](const Sample& a, const Sample& b, double t0, double t1) {
    auto v = [&](double t) { return interpolate_in(a, b, t)[2 + k]; };
    m = std::max({m, std::abs(interpolate_in(a, b, t0)[k]), std::abs(interpolate_in(a, b, t1)[k])});
    // The velocity interpolant is a quartic: four sub-intervals separate its roots in practice.
    constexpr int sub = 4;
    double ta = t0, va = v(t0);
    for (int j = 1; j <= sub; ++j) {
      const double tb = t0 + (t1 - t0) * j / sub, vb = v(tb);
      if ((va < 0) != (vb < 0) || va == 0.0) {
        const double r = va == 0.0 ? ta : bisect(v, ta, tb, va);
        m = std::max(m, std::abs(interpolate_in(a, b, r)[k]));
      }
      ta = tb;
      va = vb;
    }
  });
  return m;
}

// max |q| over the window: at the window ends and where d|q|^2/dt = 2 q.q' falls through zero
// (a local maximum; a rise through zero is a minimum), located on the dense output by the
// Illinois variant of regula falsi until |q.q'| <= 1e-13 |q| |q'| (|q| is then stationary to
// round-off) or 30 steps. On a circle q.q' is round-off everywhere: every point is the maximum.
double max_radius(const Solution& sol, Interval w) {
  double m = 0.0;
  for_each_interval(sol, w, [&](const Sample& a, const Sample& b, double t0, double t1) {
    const auto at = [&](double t) { return interpolate_in(a, b, t); };
    const auto rate = [](const State& s) { return dot(position(s), velocity(s)); };
    const auto flat = [](const State& s) {
      return std::abs(dot(position(s), velocity(s))) <=
             1e-13 * norm(position(s)) * norm(velocity(s));
    };
    State sa = at(t0);
    m = std::max({m, norm(position(sa)), norm(position(at(t1)))});
    constexpr int sub = 4; // as for the coordinates: four sub-intervals separate the roots
    double ta = t0, va = rate(sa);
    for (int j = 1; j <= sub; ++j) {
      const double tb = t0 + (t1 - t0) * j / sub;
      const State sb = at(tb);
      const double vb = rate(sb);
      m = std::max(m, norm(position(sb)));
      if (va > 0.0 && vb <= 0.0 && !flat(sa) && !flat(sb)) {
        double lo = ta, hi = tb, flo = va, fhi = vb;
        int side = 0;
        for (int k = 0; k < 30 && hi > lo; ++k) {
          const double t = (lo * fhi - hi * flo) / (fhi - flo);
          const State s = at(t);
          const double f = rate(s);
          m = std::max(m, norm(position(s)));
          if (flat(s)) break;
          if (f > 0.0) {
            lo = t;
            flo = f;
            if (side == -1) fhi *= 0.5;
            side = -1;
          } else {
            hi = t;
            fhi = f;
            if (side == 1) flo *= 0.5;
            side = 1;
          }
        }
      }
      ta = tb;
      va = vb;
      sa = sb;
    }
  });
  return m;
}

// Maximal intervals inside the window where g(state) <= threshold, found on the dense output
// (crossings refined by bisection), kept when at least min_length long.
std::vector<Interval> below(const Solution& sol, Interval w,
                            const std::function<double(const State&)>& g, double threshold,
                            double min_length) {
  std::vector<Interval> out;
  bool inside = false;
  double begin = 0.0;
  auto close = [&](double end) {
    if (inside && end - begin >= min_length && end > begin) out.push_back({begin, end});
    inside = false;
  };
  for_each_interval(sol, w, [&](const Sample& a, const Sample& b, double t0, double t1) {
    auto h = [&](double t) { return g(interpolate_in(a, b, t)) - threshold; };
    constexpr int sub = 4;
    double ta = t0, ha = h(t0);
    if (!inside && ha <= 0) {
      inside = true;
      begin = t0;
    }
    for (int j = 1; j <= sub; ++j) {
      const double tb = t0 + (t1 - t0) * j / sub, hb = h(tb);
      if ((ha <= 0) != (hb <= 0)) {
        const double r = bisect(h, ta, tb, ha);
        if (hb <= 0) {
          inside = true;
          begin = r;
        } else {
          close(r);
        }
      }
      ta = tb;
      ha = hb;
    }
  });
  close(w.end);
  return out;
}

// Exact solvers: maximal runs of samples with component k of the velocity exactly zero.
std::vector<Interval> exactly_zero(const Solution& sol, Interval w, int k) {
  std::vector<Interval> out;
  const auto& s = sol.samples;
  std::size_t i = 0;
  while (i < s.size()) {
    if (s[i].state[2 + k] != 0.0) {
      ++i;
      continue;
    }
    std::size_t j = i;
    while (j + 1 < s.size() && s[j + 1].state[2 + k] == 0.0) ++j;
    // The true ends (not clipped): a stop is counted in the period where it begins.
    if (s[j].t > s[i].t && s[j].t > w.begin && s[i].t < w.end) out.push_back({s[i].t, s[j].t});
    i = j + 1;
  }
  return out;
}

double count_begins(const std::vector<Interval>& v, Interval w, double sol_begin) {
  // An interval is a stop of this period when it begins in [w.begin, w.end). One that reaches
  // back to the start of the record began earlier (or is permanent rest): not counted.
  double n = 0;
  for (const Interval& i : v)
    if (i.begin >= w.begin && i.begin < w.end && i.begin > sol_begin) ++n;
  return n;
}

} // namespace

OrbitShape classify_orbit(const std::vector<Vec2>& p, double rest_extent) {
  OrbitShape shape;
  shape.ellipse_residual = nan;
  shape.axis_ratio = nan;
  if (p.empty()) {
    shape.orbit = "rest";
    return shape;
  }
  Vec2 c;
  for (Vec2 q : p) c += q;
  c = c / static_cast<double>(p.size());
  for (Vec2 q : p) shape.extent = std::max(shape.extent, norm(q - c));
  if (shape.extent <= rest_extent) {
    shape.orbit = "rest";
    return shape;
  }
  // Principal axes of the points.
  Eigen::Matrix2d C = Eigen::Matrix2d::Zero();
  for (Vec2 q : p) {
    const Eigen::Vector2d d((q.x - c.x) / shape.extent, (q.y - c.y) / shape.extent);
    C += d * d.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> pa(C);
  const double l0 = std::max(pa.eigenvalues()(0), 0.0), l1 = pa.eigenvalues()(1);
  shape.line_residual = std::sqrt(l0 / l1);
  if (shape.line_residual <= 1e-6) {
    shape.orbit = "line";
    return shape;
  }
  // Algebraic conic fit A x^2 + B xy + C y^2 + D x + E y + F = 0 on normalised points:
  // the eigenvector of the scatter matrix with the smallest eigenvalue.
  Eigen::Matrix<double, 6, 6> S = Eigen::Matrix<double, 6, 6>::Zero();
  for (Vec2 q : p) {
    const double x = (q.x - c.x) / shape.extent, y = (q.y - c.y) / shape.extent;
    Eigen::Matrix<double, 6, 1> row;
    row << x * x, x * y, y * y, x, y, 1.0;
    S += row * row.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 6, 6>> es(S);
  const Eigen::Matrix<double, 6, 1> a = es.eigenvectors().col(0);
  const double A = a(0), B = a(1), Cc = a(2), D = a(3), E = a(4), F = a(5);
  if (4 * A * Cc - B * B <= 0) {
    shape.orbit = "curve";
    return shape;
  }
  double worst = 0.0;
  for (Vec2 q : p) {
    const double x = (q.x - c.x) / shape.extent, y = (q.y - c.y) / shape.extent;
    const double Q = A * x * x + B * x * y + Cc * y * y + D * x + E * y + F;
    const double gx = 2 * A * x + B * y + D, gy = B * x + 2 * Cc * y + E;
    const double gn = std::hypot(gx, gy);
    worst = std::max(worst, gn > 0 ? std::abs(Q) / gn : std::numeric_limits<double>::infinity());
  }
  shape.ellipse_residual = worst; // in units of the extent
  Eigen::Matrix2d M;
  M << A, B / 2, B / 2, Cc;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> me(M);
  const double e0 = std::abs(me.eigenvalues()(0)), e1 = std::abs(me.eigenvalues()(1));
  shape.axis_ratio = std::sqrt(std::min(e0, e1) / std::max(e0, e1)); // semi-axes ~ 1/sqrt(e)
  if (worst > 1e-3) {
    shape.orbit = "curve";
  } else {
    shape.orbit = shape.axis_ratio >= 1.0 - 1e-3 ? "circle" : "ellipse";
  }
  return shape;
}

std::string_view to_string(WindowKind k) {
  switch (k) {
  case WindowKind::last_period:
    return "last_period";
  case WindowKind::whole_run:
    return "whole_run";
  case WindowKind::short_run:
    return "short_run";
  case WindowKind::none:
    return "none";
  }
  return "none";
}

namespace {

// Every statistic NaN (or empty): what a run that did not finish reports.
void no_statistics(Analysis& an) {
  an.window = {nan, nan};
  an.window_periods = nan;
  an.steady_residual = nan;
  an.max_abs_x = an.max_abs_y = nan;
  an.stops_in_window = an.stops_x_in_window = an.stops_y_in_window = an.events_in_window = nan;
  an.stops_per_period = an.stops_x_per_period = an.stops_y_per_period = nan;
  an.events_per_period = an.stops_per_x_cycle = an.stops_per_y_cycle = nan;
  an.stick_fraction = an.max_friction = an.stick_speed = nan;
  an.shape = OrbitShape{"", nan, nan, nan, nan};
}

std::string g(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

} // namespace

std::string describe_window(const Scene& scene, const Solution& sol, const Analysis& an) {
  const std::string w = "[" + g(an.window.begin) + ", " + g(an.window.end) + "]";
  const std::string T = an.period ? g(*an.period) : "";
  switch (an.window_kind) {
  case WindowKind::last_period:
    return "the last period " + w + " of " + g(an.periods) + " (T = " + T + ")";
  case WindowKind::whole_run:
    return "the whole run " + w +
           ", transient included (no statistics period: give run.period to analyse one)";
  case WindowKind::short_run:
    return "all of the " + std::string(sol.t_begin > 0 ? "record " : "run ") + w + ", " +
           g(an.window_periods) + " of a period T = " + T +
           ": counts are of this window, per-period numbers and the orbit class are not given";
  case WindowKind::none:
    if (sol.ok()) return "none: fewer than two samples were recorded, so there are no statistics";
    return "none: the run did not finish (" + std::string(to_string(sol.status)) +
           " at t = " + g(sol.t_end) + " of " + g(run_duration(scene)) +
           "), so it has no statistics";
  }
  return {};
}

Analysis analyse(const Scene& scene, const Solution& sol, const AnalysisOptions& options) {
  Analysis an;
  an.period = statistics_period(scene);
  const double t1 = sol.t_end;
  const double T = an.period ? *an.period : t1 - sol.t_begin;
  an.periods = an.period && T > 0 ? t1 / T : nan;
  if (!sol.ok() || sol.samples.size() < 2 || !(T > 0)) {
    an.window_kind = WindowKind::none;
    no_statistics(an);
    return an;
  }
  an.window = {std::max(sol.t_begin, t1 - T), t1};
  const Interval w = an.window;
  const double W = w.length();
  // A whole period was recorded when t1 - T >= t_begin (W is then T to round-off).
  const bool short_run = an.period && t1 - T < sol.t_begin;
  an.window_kind = !an.period  ? WindowKind::whole_run
                   : short_run ? WindowKind::short_run
                               : WindowKind::last_period;
  an.window_periods = an.period ? W / T : nan;
  // Intervals are searched from one period before the window, so that one which began before it
  // keeps its true beginning and is not counted as a stop of this period.
  const Interval lookback{std::max(sol.t_begin, w.begin - T), w.end};
  if (W <= 0) {
    no_statistics(an);
    an.window_kind = WindowKind::none;
    return an;
  }

  // Speed scale and the friction locus over the window.
  double vmax = 0.0;
  for (const Sample& s : sol.samples)
    if (s.t >= w.begin && s.t <= w.end) {
      vmax = std::max(vmax, norm(velocity(s.state)));
      an.max_friction = std::max(an.max_friction, norm(s.friction));
    }

  an.max_abs_x = max_abs_coordinate(sol, w, 0);
  an.max_abs_y = max_abs_coordinate(sol, w, 1);

  an.max_radius = max_radius(sol, w);

  // Positions over the window, evenly in time, for the orbit class.
  if (options.shape) {
    constexpr int N = 2048;
    std::vector<Vec2> pts;
    pts.reserve(N + 1);
    for (int j = 0; j <= N; ++j) pts.push_back(position(interpolate(sol, w.begin + W * j / N)));
    const double scale = scene.forcing.x.amplitude_bound() + scene.forcing.y.amplitude_bound() +
                         norm(position(scene.start)) + norm(velocity(scene.start));
    an.shape = classify_orbit(pts, 1e-9 * scale);
  }
  // the steadiness scale: the orbit's extent, or without the class max |q| (>= extent / 2)
  const double extent = options.shape ? an.shape.extent : an.max_radius;

  // Periodic residual |state(t_end) - state(t_end - T)| and steadiness.
  if (an.period && t1 - T >= sol.t_begin) {
    const State a = interpolate(sol, t1), b = interpolate(sol, t1 - T);
    double r2 = 0.0;
    for (int k = 0; k < 4; ++k) r2 += (a[k] - b[k]) * (a[k] - b[k]);
    an.steady_residual = std::sqrt(r2);
    an.steady = an.steady_residual <= 1e-6 * (1.0 + extent + vmax);
  } else {
    an.steady_residual = nan;
  }

  // Stick intervals: exact from the solver, or thresholded for smooth models.
  std::vector<Interval> whole;
  if (sol.exact_stick) {
    for (const StickInterval& s : sol.stick_intervals) {
      const double b = std::max(s.begin, w.begin), e = std::min(s.end, w.end);
      if (e > b) {
        an.stick_intervals.push_back(s);
        whole.push_back({s.begin, s.end});
      }
    }
    an.stick_x = exactly_zero(sol, lookback, 0);
    an.stick_y = exactly_zero(sol, lookback, 1);
  } else {
    an.stick_speed = scene.run.stick_speed * vmax;
    const double min_len = scene.run.stick_min_duration * T;
    auto in_window = [&](std::vector<Interval> v) {
      std::erase_if(v, [&](const Interval& i) { return i.end <= w.begin || i.begin >= w.end; });
      return v;
    };
    auto speed = [](const State& s) { return norm(velocity(s)); };
    auto speed_x = [](const State& s) { return std::abs(s[ivx]); };
    auto speed_y = [](const State& s) { return std::abs(s[ivy]); };
    whole = in_window(below(sol, lookback, speed, an.stick_speed, min_len));
    for (const Interval& i : whole)
      an.stick_intervals.push_back({i.begin, i.end, position(interpolate(sol, i.begin))});
    an.stick_x = in_window(below(sol, lookback, speed_x, an.stick_speed, min_len));
    an.stick_y = in_window(below(sol, lookback, speed_y, an.stick_speed, min_len));
  }
  an.stops_in_window = count_begins(whole, w, sol.t_begin);
  an.stops_x_in_window = count_begins(an.stick_x, w, sol.t_begin);
  an.stops_y_in_window = count_begins(an.stick_y, w, sol.t_begin);
  double stuck = 0.0;
  for (const Interval& i : whole) stuck += std::min(i.end, w.end) - std::max(i.begin, w.begin);
  an.stick_fraction = stuck / W;
  double events = 0;
  for (const Event& e : sol.events)
    if (e.t >= w.begin && e.t < w.end) ++events;
  an.events_in_window = events;
  // Per period: the window is one period (or, without a period, the unit). A shorter window is
  // not extrapolated: 1 stop in 0.1 period is not 10 stops per period.
  const double per = an.window_kind == WindowKind::short_run ? nan : 1.0;
  an.stops_per_period = an.stops_in_window / per;
  an.stops_x_per_period = an.stops_x_in_window / per;
  an.stops_y_per_period = an.stops_y_in_window / per;
  an.events_per_period = events / per;
  if (an.window_kind == WindowKind::short_run) an.shape.orbit.clear();

  // The paper's apparent count (docs/physics.md, errata 11): whole-mass stops per forcing cycle of
  // an axis. A cycle count of 0 (unforced axis) gives NaN.
  auto cycles = [&](const AxisForcing& f) {
    const double O = f.max_frequency();
    return O > 0 ? T * O / (2 * std::numbers::pi) : nan;
  };
  an.stops_per_x_cycle = an.stops_per_period / cycles(scene.forcing.x);
  an.stops_per_y_cycle = an.stops_per_period / cycles(scene.forcing.y);
  return an;
}

} // namespace coulomb2d
