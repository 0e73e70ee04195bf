// `coulomb2d reference ...`: the closed forms of the reference library on the command line
// (issue 4): denhartog, boundary, circle, two-stop, and the extras chart and free-decay.
#include <cmath>
#include <functional>
#include <iomanip>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "commands.hpp"
#include "coulomb2d/reference/circle.hpp"
#include "coulomb2d/reference/den_hartog.hpp"
#include "coulomb2d/reference/den_hartog_boundary.hpp"
#include "coulomb2d/reference/free_decay.hpp"
#include "coulomb2d/reference/two_stop.hpp"

namespace coulomb2d::app {

namespace {

namespace ref = coulomb2d::reference;
using nlohmann::json;

/// The options of one subcommand (kept alive by the callbacks).
struct Options {
  double beta = NAN, Omega = NAN, xi = NAN, mu_k = NAN, x0 = NAN;
  double mu_s = NAN; // defaults to mu_k
  bool json = false;
};

/// The shortest text that reads back as v (nlohmann's round-trip formatting); nan and inf spelled.
std::string number(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return json(v).dump();
}

/// The range of Omega the closed forms answer in bounded time and to full accuracy:
///  - below 1e-3 the cost grows as 1/Omega (the slides of two-stop and of the boundary are scanned
///    at 128 points per natural period over a half forcing period: two-stop at Omega 1e-6 took
///    7.5 s here and 62 s elsewhere; at 1e-3 it takes 1.5 s), and past 1e4 natural periods per
///    slide the scan grows coarser than a natural period (linear_flow.cpp, automatic_samples);
///  - above 1e4 the coefficient a1 = (Phi00 - Phi11 - 1 + det Phi)/D of Den Hartog's solution
///    is a difference of terms of order one that is itself of order h^3 (h = pi/Omega): its
///    relative round-off error is about eps/h^2 = eps Omega^2/pi^2, 2e-9 at Omega = 1e4 and 2e-5
///    at 1e6 (measured: X0 Omega^2 moved by 1.6e-5 between 1e4 and 1e6 where the physics moves it
///    by 1e-9), and Omega^2 overflowed the circle's quadratic beyond ~1e77.
/// The forces (beta, mu_k, mu_s, x0) have no bound: the closed forms scale them (reference/src/
/// scaling.hpp). xi <= 1e12, as in scene files ((xi Omega)^2 must not overflow).
constexpr double Omega_min = 1e-3, Omega_max = 1e4, xi_max = 1e12;

/// A message naming the first bad option (empty when all are fine). `which` lists the options in
/// use by the subcommand.
std::string check_options(const Options& o, const std::string& which,
                          const std::function<std::string(const char*, double)>& given) {
  const auto finite = [](double v) { return std::isfinite(v); };
  const auto uses = [&](const char* name) { return which.find(name) != std::string::npos; };
  if (uses("beta") && !(finite(o.beta) && o.beta >= 0.0))
    return "--beta must be a finite number >= 0 (got " + given("--beta", o.beta) + ")";
  if (uses("Omega") && !(finite(o.Omega) && o.Omega >= Omega_min && o.Omega <= Omega_max))
    return "--Omega must be a number in [1e-3, 1e4] (got " + given("--Omega", o.Omega) +
           "; outside it the closed forms are slow or lose accuracy: docs/outputs.md)";
  if (uses("xi") && !(finite(o.xi) && o.xi >= 0.0 && o.xi <= xi_max))
    return "--xi must be a number in [0, 1e12] (got " + given("--xi", o.xi) + ")";
  if (uses("mu") && !(finite(o.mu_k) && o.mu_k >= 0.0))
    return "--mu-k must be a finite number >= 0 (got " + given("--mu-k", o.mu_k) + ")";
  if (uses("mu") && !(finite(o.mu_s) && o.mu_s >= o.mu_k))
    return "--mu-s must be a finite number >= --mu-k = " + given("--mu-k", o.mu_k) + " (got " +
           given("--mu-s", o.mu_s) + ")";
  if (uses("x0") && !finite(o.x0))
    return "--x0 must be a finite number (got " + given("--x0", o.x0) + ")";
  return {};
}

/// Prints the JSON object, or a two-column table of its scalar members.
void print(const json& j, bool as_json) {
  if (as_json) {
    std::cout << j.dump() << '\n';
    return;
  }
  for (const auto& [key, value] : j.items()) {
    std::string text;
    if (value.is_number_float())
      text = number(value.get<double>());
    else if (value.is_string())
      text = value.get<std::string>();
    else
      text = value.dump();
    std::cout << std::left << std::setw(18) << key << ' ' << text << '\n';
  }
}

json or_null(double v) {
  return std::isfinite(v) ? json(v) : json(nullptr);
}

/// Adds --beta --Omega --xi --mu-k --mu-s (as listed in `which`) and --json.
void add_options(CLI::App* sub, Options& o, const std::string& which) {
  if (which.find("beta") != std::string::npos)
    sub->add_option("--beta", o.beta, "forcing amplitude beta (>= 0)")->required();
  if (which.find("Omega") != std::string::npos)
    sub->add_option("--Omega", o.Omega, "forcing frequency Omega (> 0)")->required();
  if (which.find("x0") != std::string::npos)
    sub->add_option("--x0", o.x0, "start position (at rest)")->required();
  if (which.find("xi") != std::string::npos)
    sub->add_option("--xi", o.xi, "viscous damping xi = 2 zeta (>= 0)")->required();
  if (which.find("mu") != std::string::npos) {
    sub->add_option("--mu-k", o.mu_k, "kinetic friction coefficient mu_k (>= 0)")->required();
    sub->add_option("--mu-s", o.mu_s, "static friction coefficient mu_s (>= mu_k; default mu_k)");
  }
  sub->add_flag("--json", o.json, "print one JSON object");
}

/// Wraps a subcommand's work: defaults mu_s, validates (exit code 2 with a message on stderr).
template <class Work>
void set_callback(CLI::App* sub, const std::shared_ptr<Options>& o, std::string which,
                  int& exit_code, Work work) {
  sub->callback([o, which = std::move(which), &exit_code, work, sub]() {
    const CLI::Option* mu_s = sub->get_option_no_throw("--mu-s");
    if (mu_s != nullptr && mu_s->count() == 0) o->mu_s = o->mu_k;
    // A value is echoed as it was typed (-1e-300, not -0.000000 or a rounded form).
    const auto given = [sub](const char* flag, double v) {
      const CLI::Option* opt = sub->get_option_no_throw(flag);
      if (opt != nullptr && opt->count() > 0 && !opt->results().empty())
        return opt->results().front();
      return number(v);
    };
    if (const std::string bad = check_options(*o, which, given); !bad.empty()) {
      std::cerr << "coulomb2d reference " << sub->get_name() << ": " << bad << '\n';
      exit_code = 2;
      return;
    }
    work(*o);
    exit_code = 0;
  });
}

ref::OscillatorParameters parameters(const Options& o) {
  return {o.beta, o.Omega, o.xi, o.mu_k, o.mu_s};
}

} // namespace

void add_reference_command(CLI::App& app, int& exit_code) {
  CLI::App* cmd = app.add_subcommand(
      "reference", "Closed-form references: Den Hartog's non-stop solution and boundary, the "
                   "rotating-force circle, the two-stop orbit, free decay");
  cmd->require_subcommand(1);

  { // Den Hartog's X0, psi and the existence test
    auto o = std::make_shared<Options>();
    CLI::App* sub = cmd->add_subcommand(
        "denhartog", "Den Hartog's non-stop steady state of x'' + xi x' + x + mu_k sgn(x') = "
                     "beta cos(Omega t): amplitude X0, lag psi, existence");
    add_options(sub, *o, "beta Omega xi mu");
    set_callback(sub, o, "beta Omega xi mu", exit_code, [](const Options& opt) {
      const ref::DenHartog d = ref::den_hartog(parameters(opt));
      json j;
      j["exists"] = d.exists;
      j["failed_condition"] =
          d.exists ? json(nullptr) : json(std::string(to_string(d.failed_condition)));
      j["amplitude"] = or_null(d.amplitude);
      j["phase"] = or_null(d.phase);
      j["phi_min"] = or_null(d.phi_min);
      j["turning_force"] = or_null(d.turning_force);
      print(j, opt.json);
    });
  }
  { // the boundary
    auto o = std::make_shared<Options>();
    CLI::App* sub = cmd->add_subcommand(
        "boundary", "Den Hartog's boundary: the largest mu/beta (mu_s = mu_k) with a non-stop "
                    "motion at (Omega, xi)");
    add_options(sub, *o, "Omega xi");
    set_callback(sub, o, "Omega xi", exit_code, [](const Options& opt) {
      const ref::BoundaryPoint b = ref::den_hartog_boundary_point(opt.Omega, opt.xi);
      json j;
      j["mu_over_beta"] = b.mu_over_beta;
      j["failed_above"] = std::string(to_string(b.failed_above));
      j["turning_point_fails_above"] = b.turning_point_fails_above;
      print(j, opt.json);
    });
  }
  { // the chart
    auto o = std::make_shared<Options>();
    CLI::App* sub = cmd->add_subcommand(
        "chart", "Den Hartog's chart: the boundary over Omega = 0.2..3 (step 0.05), xi in {0, "
                 "0.1, 0.5, 1}");
    sub->add_flag("--json", o->json, "print a JSON array of rows");
    set_callback(sub, o, "", exit_code, [](const Options& opt) {
      const auto rows = ref::den_hartog_chart();
      if (opt.json) {
        json arr = json::array();
        for (const auto& r : rows)
          arr.push_back({{"Omega", r.Omega},
                         {"xi", r.xi},
                         {"mu_over_beta", r.mu_over_beta},
                         {"failed_above", std::string(to_string(r.failed_above))},
                         {"turning_point_fails_above", r.turning_point_fails_above}});
        std::cout << arr.dump() << '\n';
        return;
      }
      std::cout << "xi     Omega  mu/beta       first stop above the boundary\n";
      for (const auto& r : rows) {
        const char* where = r.failed_above == ref::DenHartogFailure::root ? "none (no steady state)"
                            : r.turning_point_fails_above                 ? "at the turning point"
                                                          : "inside the half-period";
        std::cout << std::left << std::fixed << std::setprecision(2) << std::setw(7) << r.xi
                  << std::setw(7) << r.Omega << std::setprecision(10) << std::setw(14)
                  << r.mu_over_beta << where << '\n';
      }
    });
  }
  { // the circle
    auto o = std::make_shared<Options>();
    CLI::App* sub = cmd->add_subcommand(
        "circle", "The exact circle of the symmetric 2-D oscillator under the rotating force "
                  "beta (cos Omega t, sin Omega t)");
    add_options(sub, *o, "beta Omega xi mu");
    set_callback(sub, o, "beta Omega xi mu", exit_code, [](const Options& opt) {
      const ref::Circle c = ref::rotating_circle(opt.beta, opt.Omega, opt.xi, opt.mu_k, opt.mu_s);
      json j;
      j["moves"] = c.moves;
      j["exists"] = c.exists;
      j["radius"] = or_null(c.radius);
      j["phase"] = or_null(c.phase);
      print(j, opt.json);
    });
  }
  { // the two-stop orbit
    auto o = std::make_shared<Options>();
    CLI::App* sub = cmd->add_subcommand(
        "two-stop", "The symmetric two-stop steady orbit of the 1-D oscillator (stick at +-Z)");
    add_options(sub, *o, "beta Omega xi mu");
    set_callback(sub, o, "beta Omega xi mu", exit_code, [](const Options& opt) {
      const ref::TwoStop t = ref::two_stop(parameters(opt));
      json j;
      j["exists"] = t.exists;
      j["stick_position"] = or_null(t.stick_position);
      j["stick_fraction"] = or_null(t.stick_fraction);
      j["breakaway_phase"] = or_null(t.breakaway_phase);
      j["slide_time"] = or_null(t.slide_time);
      j["reason"] = t.reason;
      print(j, opt.json);
    });
  }
  { // free decay
    auto o = std::make_shared<Options>();
    CLI::App* sub = cmd->add_subcommand(
        "free-decay", "Free decay (beta = 0) from rest at x0: the successive rest positions");
    add_options(sub, *o, "x0 xi mu");
    set_callback(sub, o, "x0 xi mu", exit_code, [](const Options& opt) {
      const auto x = ref::free_decay_extremes(opt.x0, opt.xi, opt.mu_k, opt.mu_s);
      json j;
      j["extremes"] = x;
      j["half_period"] = or_null(ref::free_decay_half_period(opt.xi));
      print(j, opt.json);
    });
  }
}

} // namespace coulomb2d::app
