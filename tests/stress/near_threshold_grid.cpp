// The near-threshold grid (issue 20, "Stick-slip at the breakaway threshold"; ctest label
// `stress`): every base of tests/exact/near_threshold.hpp x mu_s/mu_k in {1, 1 + 1e-9, 1 + 1e-6,
// 1 + 1e-3} x forcing delta = 1e-3 ... 1e-9 above mu_s, at rtol 1e-8 and 1e-12, with the exact
// model's 2-D event solver. Each run must finish in bounded work (<= 5000 steps; the most
// measured: 1393), and its events are cross-checked:
//  - 1-D bases (the motion stays on a line): every event against the closed-form 1-D solver:
//    kinds equal, positions to 10 atol, breakaway times to 1e-9 plus 10 atol/(d|F_in|/dt) (a
//    stick position known to 10 atol moves the crossing of |F_in| = mu_s by that), stop times to
//    100 rtol (1 + t) plus atol/rate (a velocity error of atol moves a stop by atol/rate, rate =
//    mu_k - |F_in|);
//  - 2-D bases: the first stop against the independent integration of sigma_reference.hpp
//    (GSL bsimp in sigma) from the solver's breakaway: the kind, the position to 1e-12 (and 10
//    atol), the time to 100 atol/rate; where that reference does not reach the stop within
//    1e5 steps (starts with |F_in| = mu_k and delta <= 1e-7: t(sigma) has a pole there) the run is
//    reported as unverified, not as a pass.
// Prints progress; writes near_threshold.json and near_threshold.md into the folder argv[1].
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "../exact/near_threshold.hpp"
#include "../exact/sigma_reference.hpp"
#include "coulomb2d/solve.hpp"
#include "progress.hpp"

using namespace coulomb2d;
using nlohmann::json;

namespace {

constexpr long reference_steps = 100'000; // of sigma_first_stop (~10 s)

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", v);
  return b;
}

struct Verdict {
  std::string verdict = "pass"; // pass | fail | unverified
  std::string detail;
  double worst_dt_over_tol = 0.0, worst_dq = 0.0;
  void fail(const std::string& why) {
    verdict = "fail";
    if (!detail.empty()) detail += "; ";
    detail += why;
  }
};

Verdict check_line(const Scene& s, const Solution& ev, double rtol) {
  Verdict v;
  const double atol = rtol / 100.0;
  const Solution an = solve_exact_analytic_1d(s, {});
  if (!an.ok()) {
    v.verdict = "unverified";
    v.detail = "the analytic solver failed: " + an.message;
    return v;
  }
  if (ev.events.size() != an.events.size()) {
    v.fail(std::to_string(ev.events.size()) + " events, the analytic solver " +
           std::to_string(an.events.size()));
    return v;
  }
  for (std::size_t i = 0; i < ev.events.size(); ++i) {
    const Event &a = ev.events[i], &b = an.events[i];
    if (a.kind != b.kind) v.fail("event " + std::to_string(i) + " kind");
    const double dq = norm(a.position - b.position), dt = std::abs(a.t - b.t);
    v.worst_dq = std::max(v.worst_dq, dq);
    if (dq > 10.0 * atol) v.fail("event " + std::to_string(i) + " |dq| " + num(dq));
    const Vec2 F_in = s.forcing.value(b.t) - b.position;
    const double slope = std::abs(dot(F_in, s.forcing.rate(b.t))) / norm(F_in); // d|F_in|/dt
    const double tol = b.kind == EventKind::breakaway
                           ? 1e-9 + 10.0 * atol / slope
                           : 100.0 * rtol * (1.0 + b.t) + atol / (s.system.mu_k - norm(F_in));
    v.worst_dt_over_tol = std::max(v.worst_dt_over_tol, dt / tol);
    if (!(dt <= tol)) v.fail("event " + std::to_string(i) + " |dt| " + num(dt));
  }
  if (v.detail.empty())
    v.detail = std::to_string(ev.events.size()) + " events as the analytic solver";
  return v;
}

// The reference of one scene, computed once for both tolerances (the first breakaway, from rest,
// comes before any integration: the same at every rtol).
struct PlaneReference {
  double t_b = -1.0;
  test::SigmaStop stop;
};

Verdict check_plane(const Scene& s, const Solution& ev, double rtol, PlaneReference& cache) {
  Verdict v;
  const double atol = rtol / 100.0;
  if (ev.events.size() < 2 || ev.events[0].kind != EventKind::breakaway) {
    v.fail("no breakaway and first stop");
    return v;
  }
  const Event &brk = ev.events[0], &stop = ev.events[1];
  if (cache.t_b != brk.t) {
    cache.t_b = brk.t;
    cache.stop = test::sigma_first_stop(s, brk.t, 1e-13, reference_steps);
  }
  const test::SigmaStop& ref = cache.stop;
  if (!ref.stopped) {
    v.verdict = "unverified";
    v.detail = "the reference did not reach the first stop in " + std::to_string(reference_steps) +
               " steps";
    return v;
  }
  if (stop.kind != EventKind::stop) v.fail("the first event after the breakaway is not a stop");
  const double dq = norm(stop.position - ref.q), dt = std::abs(stop.t - ref.t);
  const double tol = 100.0 * atol / ref.rate;
  v.worst_dq = dq;
  v.worst_dt_over_tol = dt / tol;
  if (dq > std::max(1e-12, 10.0 * atol)) v.fail("|dq*| " + num(dq));
  if (!(dt <= tol)) v.fail("|dt*| " + num(dt) + " > 100 atol/rate " + num(tol));
  if (v.detail.empty())
    v.detail = "first stop: |dt*| " + num(dt) + " (" + num(dt * ref.rate / atol) +
               " atol/rate), |dq*| " + num(dq);
  return v;
}

} // namespace

int main(int argc, char** argv) {
  const std::filesystem::path out = argc > 1 ? argv[1] : "stress";
  std::filesystem::create_directories(out);
  const std::vector<double> ratios = {1.0, 1.0 + 1e-9, 1.0 + 1e-6, 1.0 + 1e-3};
  const std::vector<double> deltas = {1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8, 1e-9};
  const std::vector<double> rtols = {1e-8, 1e-12};
  const auto bases = test::threshold_bases();
  stress::Progress progress(static_cast<int>(bases.size() * ratios.size() * deltas.size()));
  json rows = json::array();
  int passed = 0, failed = 0, unverified = 0;
  std::string md = "| base | mu_s/mu_k - 1 | delta | rtol | status | steps | events | verdict | "
                   "check |\n|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& b : bases)
    for (double ratio : ratios)
      for (double delta : deltas) {
        progress.next(b.name + " mu_s/mu_k - 1 = " + num(ratio - 1.0) + ", delta = " + num(delta));
        PlaneReference reference;
        for (double rtol : rtols) {
          Scene s = test::threshold_scene(b, delta, ratio);
          s.run.rtol = rtol;
          s.run.max_steps = 100'000;
          const Solution sol = solve_exact_event(s, {});
          Verdict v;
          if (!sol.ok()) {
            v.fail(std::string(to_string(sol.status)) + ": " + sol.message);
          } else if (sol.stats.steps > 5000) {
            v.fail("unbounded work: " + std::to_string(sol.stats.steps) + " steps");
          } else {
            v = b.line ? check_line(s, sol, rtol) : check_plane(s, sol, rtol, reference);
          }
          (v.verdict == "pass" ? passed : v.verdict == "fail" ? failed : unverified) += 1;
          rows.push_back({{"base", b.name},
                          {"ratio_minus_1", ratio - 1.0},
                          {"delta", delta},
                          {"rtol", rtol},
                          {"status", std::string(to_string(sol.status))},
                          {"steps", sol.stats.steps},
                          {"rhs_calls", sol.stats.rhs_calls},
                          {"events", sol.stats.events},
                          {"verdict", v.verdict},
                          {"detail", v.detail},
                          {"worst_dt_over_tolerance", v.worst_dt_over_tol},
                          {"worst_dq", v.worst_dq}});
          char line[640];
          std::snprintf(
              line, sizeof line, "| %s | %s | %s | %s | %s | %lld | %lld | %s | %s |\n",
              b.name.c_str(), num(ratio - 1.0).c_str(), num(delta).c_str(), num(rtol).c_str(),
              std::string(to_string(sol.status)).c_str(), static_cast<long long>(sol.stats.steps),
              static_cast<long long>(sol.stats.events), v.verdict.c_str(), v.detail.c_str());
          md += line;
          std::printf("    rtol %-6s %-10s %6lld steps: %s  %s\n", num(rtol).c_str(),
                      std::string(to_string(sol.status)).c_str(),
                      static_cast<long long>(sol.stats.steps), v.verdict.c_str(), v.detail.c_str());
          std::fflush(stdout);
        }
      }
  std::ofstream(out / "near_threshold.json") << json{{"rows", rows},
                                                     {"passed", passed},
                                                     {"failed", failed},
                                                     {"unverified", unverified},
                                                     {"seconds", progress.seconds()}}
                                                    .dump(1)
                                             << '\n';
  std::ofstream(out / "near_threshold.md") << md;
  std::printf("%d passed, %d failed, %d unverified (%.0f s)\n", passed, failed, unverified,
              progress.seconds());
  return failed ? 1 : 0;
}
