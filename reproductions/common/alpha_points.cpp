// Integrator-converged alpha points (alpha_points.hpp).
#include "alpha_points.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace coulomb2d::repro {

namespace {
constexpr double nan = std::numeric_limits<double>::quiet_NaN();
json num(double v) {
  return std::isfinite(v) ? json(v) : json(nullptr);
}
} // namespace

std::vector<Rung> default_ladder(double alpha, bool full) {
  std::vector<double> dopri5, rosenbrock4;
  if (alpha <= 1e4)
    dopri5 = full ? std::vector<double>{1e-8, 1e-10, 1e-12} : std::vector<double>{1e-8, 1e-10};
  // rosenbrock4's steps grow like rtol^(-1/2) (its error estimate is of order 3): half decades
  // keep each rung affordable (Fig. 8 over 3 periods: 1.8e5 steps at 1e-8, 1.8e6 at 1e-10)
  if (alpha >= 1e4)
    rosenbrock4 = full ? std::vector<double>{1e-8, 1e-9, 1e-10, 1e-11}
                       : std::vector<double>{1e-8, 1e-9, 1e-10};
  std::vector<Rung> l;
  l.reserve(dopri5.size() + rosenbrock4.size());
  for (double r : dopri5) l.push_back(Rung{Method::dopri5, r});
  for (double r : rosenbrock4) l.push_back(Rung{Method::rosenbrock4, r});
  return l;
}

json AlphaPoint::to_json() const {
  return {{"alpha", alpha},
          {"model", std::string(to_string(model))},
          {"finished", finished},
          {"integrator_converged", converged},
          {"error_resolved", resolved},
          {"verdict", verdict},
          {"method", method},
          {"rtol", rtol},
          {"max_abs_x", num(max_abs_x)},
          {"max_abs_y", num(max_abs_y)},
          {"stick_fraction", num(stick_fraction)},
          {"stops_per_period", num(stops)},
          {"err_amplitude", num(err)},
          {"err_stick_fraction", num(err_stick)},
          {"err_stops", num(err_stops)},
          {"integrator_spread", num(spread)},
          {"seconds", seconds},
          {"runs", runs}};
}

AlphaPoint converged_point(const Scene& base, const Run& exact, Model model, double alpha,
                           const std::vector<Rung>& ladder, double periods, bool need_steady) {
  AlphaPoint p;
  p.alpha = alpha;
  p.model = model;
  const double scale = std::max(exact.an.max_abs_x, exact.an.max_abs_y);
  struct Answer {
    Method method;
    double rtol;
    bool ok;
    double x, y, stick, stops, err;
  };
  std::vector<Answer> answers;
  auto solve_rung = [&](const Rung& g) {
    Scene s = with_model(base, model, alpha);
    s.run.method = g.method;
    s.run.rtol = g.rtol;
    s.run.atol = g.rtol / 100;
    if (periods > 0) s.run.periods = periods;
    s.run.max_steps = 20'000'000;
    const Run r = run("alpha " + fmt(alpha), s);
    p.seconds += r.seconds;
    const bool ok = r.sol.ok() && (r.an.steady || !need_steady);
    const double err = std::max(std::abs(r.an.max_abs_x - exact.an.max_abs_x),
                                std::abs(r.an.max_abs_y - exact.an.max_abs_y));
    p.runs.push_back({{"method", std::string(to_string(g.method))},
                      {"rtol", g.rtol},
                      {"status", std::string(to_string(r.sol.status))},
                      {"steady", r.an.steady},
                      {"steady_residual", num(r.an.steady_residual)},
                      {"max_abs_x", r.an.max_abs_x},
                      {"max_abs_y", r.an.max_abs_y},
                      {"stick_fraction", r.an.stick_fraction},
                      {"stops_per_period", r.an.stops_per_period},
                      {"err_amplitude", num(err)},
                      {"steps", r.sol.stats.steps},
                      {"seconds", r.seconds}});
    return Answer{g.method,
                  g.rtol,
                  ok,
                  r.an.max_abs_x,
                  r.an.max_abs_y,
                  r.an.stick_fraction,
                  r.an.stops_per_period,
                  err};
  };
  auto diff = [](const Answer& a, const Answer& b) {
    return std::max(std::abs(a.x - b.x), std::abs(a.y - b.y));
  };
  // Per method: rungs in order until two successive ones, finished and steady, agree.
  const Answer* best = nullptr;
  std::vector<const Answer*> converged_methods;
  std::string why;
  int methods = 0;
  answers.reserve(ladder.size());
  for (Method m : {Method::dopri5, Method::rosenbrock4}) {
    const std::string name(to_string(m));
    const Answer* prev = nullptr;
    bool done = false, any = false;
    std::string last_why;
    for (const Rung& g : ladder) {
      if (g.method != m || done) continue;
      any = true;
      answers.push_back(solve_rung(g));
      const Answer& b = answers.back();
      if (prev) {
        const double d = diff(*prev, b), allowed = std::max(0.1 * b.err, 1e-9 * scale);
        if (!prev->ok || !b.ok) {
          last_why =
              name + (need_steady ? ": a rung did not finish steady" : ": a rung did not finish");
        } else if (d > allowed) {
          last_why = name + ": rtol " + fmt(prev->rtol, 2) + " -> " + fmt(b.rtol, 2) +
                     " moved the answer by " + fmt(d, 2) + " > " + fmt(allowed, 2);
        } else {
          p.spread = std::max(p.spread, d);
          converged_methods.push_back(&b);
          if (!best || m == Method::rosenbrock4) best = &b; // the stiff method's when both
          done = true;
        }
      }
      prev = &b;
    }
    if (any) ++methods;
    if (any && !done) why += (last_why.empty() ? name + ": one rung only" : last_why) + "; ";
  }
  // Where the ladder has both methods, both must converge (and agree, below): a dopri5 answer
  // that rosenbrock4 does not confirm may be one whose steps jumped over the sech layer.
  if (static_cast<int>(converged_methods.size()) < methods) best = nullptr;
  if (best && converged_methods.size() == 2) {
    const double d = diff(*converged_methods[0], *converged_methods[1]);
    const double allowed = std::max(0.1 * best->err, 1e-9 * scale);
    p.spread = std::max(p.spread, d);
    if (d > allowed) {
      why += "dopri5 and rosenbrock4 disagree by " + fmt(d, 2) + " > " + fmt(allowed, 2) + "; ";
      best = nullptr;
    }
  }
  if (why.size() >= 2) why.resize(why.size() - 2); // the last "; "
  const Answer& shown = best ? *best : answers.back();
  p.finished = shown.ok;
  p.converged = best != nullptr;
  p.verdict = p.converged ? "integrator-converged" : "not converged: " + why;
  p.method = std::string(to_string(shown.method));
  p.rtol = shown.rtol;
  p.max_abs_x = shown.x;
  p.max_abs_y = shown.y;
  p.stick_fraction = shown.stick;
  p.stops = shown.stops;
  p.err = shown.err;
  p.resolved = p.converged && p.err >= 1e-8 * scale;
  if (p.converged && !p.resolved) p.verdict += ", error below 1e-8 of the orbit size (unresolved)";
  p.err_stick = std::abs(shown.stick - exact.an.stick_fraction);
  p.err_stops = std::abs(shown.stops - exact.an.stops_per_period);
  return p;
}

RateFit fit_rate(const std::vector<double>& alpha, const std::vector<double>& err) {
  RateFit f;
  std::vector<double> X, Y;
  for (std::size_t i = 0; i < alpha.size() && i < err.size(); ++i)
    if (err[i] > 0 && std::isfinite(err[i]) && alpha[i] > 0) {
      X.push_back(std::log(alpha[i]));
      Y.push_back(std::log(err[i]));
    }
  f.points = static_cast<int>(X.size());
  if (f.points < 3) {
    f.slope = f.stderr_slope = f.intercept = nan;
    return f;
  }
  const double n = f.points;
  double mx = 0, my = 0;
  for (std::size_t i = 0; i < X.size(); ++i) mx += X[i] / n, my += Y[i] / n;
  double sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < X.size(); ++i) {
    sxx += (X[i] - mx) * (X[i] - mx);
    sxy += (X[i] - mx) * (Y[i] - my);
  }
  f.slope = sxy / sxx;
  f.intercept = my - f.slope * mx;
  double ss = 0;
  for (std::size_t i = 0; i < X.size(); ++i) {
    const double r = Y[i] - (f.intercept + f.slope * X[i]);
    ss += r * r;
  }
  f.stderr_slope = std::sqrt(ss / (n - 2) / sxx);
  return f;
}

} // namespace coulomb2d::repro
