// The exact run against the independent reference (independent_check.hpp).
#include "independent_check.hpp"

#include <algorithm>
#include <cmath>

#include "coulomb2d/independent/reference.hpp"
#include "coulomb2d/solve.hpp"

namespace coulomb2d::repro {

namespace {

std::string kind_name(EventKind k) {
  return std::string(to_string(k));
}
std::string kind_name(independent::EventKind k) {
  switch (k) {
  case independent::EventKind::stop:
    return "stop";
  case independent::EventKind::breakaway:
    return "breakaway";
  case independent::EventKind::reversal:
    return "reversal";
  }
  return "?";
}

double state_diff(const State& a, const std::array<double, 4>& b) {
  double e = 0.0;
  for (std::size_t i = 0; i < 4; ++i) e = std::max(e, std::abs(a[i] - b[i]));
  return e;
}

// The events and stick intervals of the span (t_begin, t_end], in time order.
std::vector<Event> events_after(const Solution& s, double t0) {
  std::vector<Event> v;
  for (const Event& e : s.events)
    if (e.t > t0) v.push_back(e);
  return v;
}
std::vector<StickInterval> sticks_after(const Solution& s, double t0) {
  std::vector<StickInterval> v;
  for (const StickInterval& i : s.stick_intervals)
    if (i.begin > t0) v.push_back(i);
  return v;
}

} // namespace

std::vector<std::string> independent_check_names(const std::string& p) {
  std::vector<std::string> v;
  for (const char* n : {"ran", "event_count", "event_kinds", "event_times", "stick_count",
                        "stick_times", "stick_positions", "amplitudes", "final_state"})
    v.push_back(p + "_independent_" + n);
  return v;
}

std::vector<std::string> with_independent_checks(const std::string& p,
                                                 std::vector<std::string> checks) {
  for (auto& n : independent_check_names(p)) checks.push_back(std::move(n));
  return checks;
}

IndependentComparison check_independent(Results& res, const std::string& p, const Run& E) {
  constexpr double eps = std::numeric_limits<double>::epsilon();
  IndependentComparison g;
  const Scene& scene = E.scene;
  const double t_end = E.sol.t_end, t0 = E.sol.t_begin;
  const Interval w = E.an.window;

  // The exact solver's companion at 10 rtol, recorded over the same span.
  Scene loose = scene;
  const double rtol = effective_rtol(scene.run);
  loose.run.rtol = 10.0 * rtol;
  loose.run.atol = 10.0 * effective_atol(scene.run);
  SolveOptions o;
  o.record_from = t0;
  const Solution B = solve(loose, o);
  const Analysis bn = B.ok() ? analyse(loose, B) : Analysis{};

  independent::Options io;
  io.rtol = rtol;
  io.window_begin = w.begin;
  const independent::Orbit r = independent::integrate(scene, t_end, io);
  const auto& ie = r.error_estimate;
  g.ran = E.sol.ok() && B.ok() && r.ok && ie.events_match && w.end == t_end;
  res.check_true(p + "_independent_ran", g.ran, Kind::quantitative,
                 "the independent reference (tests/independent, rtol " + fmt(rtol, 2) +
                     ", with its companion at rtol/10) and the exact solver's companion at " +
                     fmt(10 * rtol, 2) + " finished over the same run" +
                     (r.ok ? std::string(ie.events_match ? ""
                                                         : "; the reference's companion run "
                                                           "disagrees on the events")
                           : "; reference: " + r.message) +
                     (B.ok() ? "" : "; companion: " + B.message));
  if (!g.ran) {
    // every agreement check is recorded, and fails: a comparison that did not run is not one
    for (const auto& n : independent_check_names(p))
      if (n != p + "_independent_ran") res.check_true(n, false, Kind::quantitative, "not run");
    return g;
  }

  // ---- the exact solver's own estimates (scene's rtol against 10 rtol)
  const auto ea = events_after(E.sol, t0), eb = events_after(B, t0);
  const auto sa = sticks_after(E.sol, t0), sb = sticks_after(B, t0);
  double ex_time = ea.size() == eb.size() && sa.size() == sb.size() ? 0.0 : INFINITY, ex_pos = 0.0;
  for (std::size_t i = 0; i < std::min(ea.size(), eb.size()); ++i) {
    ex_time = std::max(ex_time, std::abs(ea[i].t - eb[i].t));
    ex_pos = std::max({ex_pos, std::abs(ea[i].position.x - eb[i].position.x),
                       std::abs(ea[i].position.y - eb[i].position.y)});
  }
  const double ex_final = state_diff(E.sol.samples.back().state, B.samples.back().state);
  const double ex_amp =
      std::max(std::abs(E.an.max_abs_x - bn.max_abs_x), std::abs(E.an.max_abs_y - bn.max_abs_y));

  // ---- tolerances (independent_check.hpp)
  const double S = std::max({1.0, r.max_abs_x, r.max_abs_y});
  g.tol_time = 4.0 * (ie.event_time + ex_time) + 64.0 * eps * t_end;
  g.tol_position = 4.0 * (ie.event_position + ex_pos) + 64.0 * eps * S;
  g.tol_final = 4.0 * (ie.final_state + ex_final) + 64.0 * eps * S;
  g.tol_amplitude = 4.0 * (ie.amplitude + ex_amp) + 64.0 * eps * S + 2e-12;
  const std::string tols = "4 (reference's estimate + exact solver's estimate) + 64 eps scale";

  // ---- events of the span, paired in order
  std::vector<independent::Event> er;
  for (const auto& e : r.events)
    if (e.t > t0) er.push_back(e);
  g.events = ea.size();
  g.events_ref = er.size();
  res.check(p + "_independent_event_count", static_cast<double>(ea.size()),
            static_cast<double>(er.size()), 0.0, Kind::quantitative,
            "stops, breakaways and reversals after t = " + fmt(t0, 6) +
                ": exact solver against the independent reference");
  g.kinds_match = true;
  g.event_time = 0.0;
  double ev_pos = 0.0;
  for (std::size_t i = 0; i < std::min(ea.size(), er.size()); ++i) {
    g.kinds_match = g.kinds_match && kind_name(ea[i].kind) == kind_name(er[i].kind);
    g.event_time = std::max(g.event_time, std::abs(ea[i].t - er[i].t));
    ev_pos = std::max(
        {ev_pos, std::abs(ea[i].position.x - er[i].x), std::abs(ea[i].position.y - er[i].y)});
  }
  res.check_true(p + "_independent_event_kinds", g.kinds_match && ea.size() == er.size(),
                 Kind::quantitative,
                 "every paired event of the same kind (stop, breakaway, reversal)");
  res.check_at_most(p + "_independent_event_times", g.event_time, g.tol_time, Kind::quantitative,
                    "max |t_exact - t_reference| over the paired events (tolerance " + tols +
                        "; event positions differ by " + fmt(ev_pos, 2) + ")");

  // ---- stick intervals of the span
  std::vector<independent::StickInterval> sr;
  for (const auto& i : r.stick_intervals)
    if (i.begin > t0) sr.push_back(i);
  g.sticks = sa.size();
  g.sticks_ref = sr.size();
  res.check(p + "_independent_stick_count", static_cast<double>(sa.size()),
            static_cast<double>(sr.size()), 0.0, Kind::quantitative,
            "stick intervals beginning after t = " + fmt(t0, 6) +
                ": exact solver against the independent reference");
  g.stick_time = sa.size() == sr.size() ? 0.0 : NAN;
  g.stick_position = g.stick_time;
  for (std::size_t i = 0; i < std::min(sa.size(), sr.size()); ++i) {
    g.stick_time = std::max(
        {g.stick_time, std::abs(sa[i].begin - sr[i].begin), std::abs(sa[i].end - sr[i].end)});
    g.stick_position = std::max({g.stick_position, std::abs(sa[i].position.x - sr[i].x),
                                 std::abs(sa[i].position.y - sr[i].y)});
  }
  res.check_at_most(p + "_independent_stick_times", g.stick_time, g.tol_time, Kind::quantitative,
                    "max over the stick intervals of |begin| and |end| differences (NaN: the "
                    "counts differ); tolerance " +
                        tols);
  res.check_at_most(p + "_independent_stick_positions", g.stick_position, g.tol_position,
                    Kind::quantitative, "max |x|, |y| difference of the stuck positions");

  // ---- amplitudes of the window, final state
  g.max_abs_x = r.max_abs_x;
  g.max_abs_y = r.max_abs_y;
  g.amplitude =
      std::max(std::abs(E.an.max_abs_x - r.max_abs_x), std::abs(E.an.max_abs_y - r.max_abs_y));
  res.check_at_most(p + "_independent_amplitudes", g.amplitude, g.tol_amplitude, Kind::quantitative,
                    "max|x|, max|y| of the last period (the reference's " + fmt(r.max_abs_x, 12) +
                        ", " + fmt(r.max_abs_y, 12) + "); tolerance " + tols +
                        " + 2e-12 (dense output)");
  g.final_state = state_diff(E.sol.samples.back().state, r.final_state);
  res.check_at_most(p + "_independent_final_state", g.final_state, g.tol_final, Kind::quantitative,
                    "max over x, y, x', y' at t_end; tolerance " + tols);

  // ---- the reference's own stop count in the window (for the figures' claims)
  double n = 0;
  for (const auto& i : r.stick_intervals)
    if (i.begin > w.begin && i.begin < w.end) ++n;
  g.stops_in_window = n;
  res.note(p + " against the independent reference: " + std::to_string(g.events) + " events, " +
           std::to_string(g.sticks) + " sticks; times " + fmt(g.event_time, 3) + " (tol " +
           fmt(g.tol_time, 3) + "), stuck positions " + fmt(g.stick_position, 3) + " (tol " +
           fmt(g.tol_position, 3) + "), amplitudes " + fmt(g.amplitude, 3) + " (tol " +
           fmt(g.tol_amplitude, 3) + "), final " + fmt(g.final_state, 3) + " (tol " +
           fmt(g.tol_final, 3) + "); reference stops in the last period " + fmt(n));
  res.extra()["independent_" + p] = {{"events", g.events},
                                     {"sticks", g.sticks},
                                     {"event_time", g.event_time},
                                     {"tol_time", g.tol_time},
                                     {"stick_time", g.stick_time},
                                     {"stick_position", g.stick_position},
                                     {"tol_position", g.tol_position},
                                     {"amplitude", g.amplitude},
                                     {"tol_amplitude", g.tol_amplitude},
                                     {"final_state", g.final_state},
                                     {"tol_final", g.tol_final},
                                     {"reference_stops_in_window", n},
                                     {"reference_max_abs_x", r.max_abs_x},
                                     {"reference_max_abs_y", r.max_abs_y},
                                     {"reference_rtol", rtol}};
  return g;
}

} // namespace coulomb2d::repro
