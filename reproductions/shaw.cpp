// Beyond the paper (issue 15): the stability of the 1-D two-stop orbits with mu_s > mu_k across
// Omega. Shaw (S. W. Shaw, "On the dynamic response of a system with dry friction", J. Sound Vib.
// 108 (1986) 305-325) reports that the symmetric motions with two stops per period can be
// unstable and that pairs of unsymmetric motions are born at the bifurcation points.
//
// The oscillator x'' + xi x' + x + F_f = beta cos(Omega t) (forcing along x, exact law, the 1-D
// solver). Its symmetric two-stop orbit (reference::two_stop: stuck at -Z, breakaway, slide,
// stuck at +Z, x(t + T/2) = -x(t)) is refined by the orbit solver (Newton on the period map); its
// stability follows from the half-period map composed with x -> -x, G, whose multiplier mu_G is
// the nonzero eigenvalue of -M_half (one is 0: a stop). The period map is G o G: mu = mu_G^2. A
// flip of G (mu_G through -1) is a pitchfork of P: two orbits that are not symmetric, mirror
// images of each other. mu_G is checked against the closed-form stop-to-stop map Z -> Z' (the
// slide from a breakaway at -Z, reference::Slide) differentiated by central differences.
//
// What it finds (xi 0.1, mu_k 0.3, mu_s 0.6): mu_G passes -1 at Omega* = 0.5942360 (mu_s 0.45:
// 0.5675318), shortly before the symmetric orbit ceases to exist (stick fraction -> 0 near 0.63).
// The flip is subcritical: the unsymmetric pair of two-stop orbits is born at Omega* on the
// side where the symmetric orbit is stable (Omega < Omega*), unstable (mu slightly above 1), its
// stick positions splitting like sqrt(Omega* - Omega); it ends at Omega 0.5928196, where one of
// its stops no longer sticks (|F_in| reaches mu_s). Beyond Omega*, a march from the unstable
// symmetric orbit lands on a distant stable unsymmetric orbit with one stick and one reversal
// per period (mu ~ 0.025). In 2-D the line orbit is not stable at all (the stops have
// mu_k < |F_in| < mu_s: off the line the mass slides back; shaw_off_the_line_no_stick).
#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include "coulomb2d/orbits/periodic_orbit.hpp"
#include "coulomb2d/reference/linear_flow.hpp"
#include "coulomb2d/reference/two_stop.hpp"
#include "coulomb2d/solve.hpp"
#include "coulomb2d/trajectory.hpp"
#include "figures.hpp"

namespace coulomb2d::repro {

namespace {

constexpr double pi = std::numbers::pi;

struct Params {
  double xi, mu_k, mu_s;
};

Scene line_scene(const Params& p, double Omega) {
  Scene s;
  s.title = "Shaw's 1-D oscillator";
  s.system.xi_x = p.xi;
  s.system.xi_y = p.xi;
  s.system.mu_s = p.mu_s;
  s.system.mu_k = p.mu_k;
  s.forcing.x = AxisForcing::harmonic(1.0, Omega, 0.0);
  s.run.model = Model::exact;
  return s;
}

double dist(const State& a, const State& b) {
  double s = 0.0;
  for (int i = 0; i < 4; ++i) s += (a[i] - b[i]) * (a[i] - b[i]);
  return std::sqrt(s);
}

// The closed-form stop-to-stop map g (the 1-D solver shares none of this): stuck at -Z, breakaway
// when F_in = beta cos(theta) + Z rises through mu_s (the branch sin(theta) < 0), slide to the
// first zero of x' at +Z'. With the reflection x -> -x, g is the half-period map G of a symmetric
// orbit and g o g the period map of any orbit with two stops that stick. The mass sticks at +Z'
// only if |F_in| <= mu_s there (F_in_at_stop >= -mu_s); g is NaN when no slide from -Z stops.
struct StopToStop {
  double Z_next = NAN, F_in_at_stop = NAN, theta_b = NAN, slide_time = NAN;
};
StopToStop stop_to_stop(const Params& p, double Omega, double Z) {
  StopToStop r;
  const double c = p.mu_s - Z;
  if (std::abs(c) > 1.0) return r;
  const double theta = 2.0 * pi - std::acos(c);
  const reference::Slide slide(1.0, Omega, p.xi, p.mu_k, 1.0, theta, {-Z, 0.0});
  const double tau = reference::first_velocity_zero(slide, 1.5 * pi / Omega);
  if (!(tau > 0.0)) return r;
  r.Z_next = slide.state(tau)[0];
  r.F_in_at_stop = slide.input_force(tau);
  r.theta_b = theta;
  r.slide_time = tau;
  return r;
}
double next_stop(const Params& p, double Omega, double Z) {
  return stop_to_stop(p, Omega, Z).Z_next;
}
// dg/dZ by central differences, h = 1e-6: truncation ~1e-12, round-off of the stop time / h ~1e-9
double next_stop_slope(const Params& p, double Omega, double Z) {
  const double h = 1e-6;
  return (next_stop(p, Omega, Z + h) - next_stop(p, Omega, Z - h)) / (2.0 * h);
}

struct Symmetric {
  bool ok = false;
  double Z = NAN, mu = NAN, mu_G = NAN, mu_G_closed = NAN, symmetry = NAN, stick_fraction = NAN;
  orbits::PeriodicOrbit orbit;
};

// The symmetric orbit at Omega: the closed form, refined by Newton, and its half-period map.
Symmetric symmetric(const Params& p, double Omega, bool probe = false) {
  Symmetric r;
  const reference::OscillatorParameters op{1.0, Omega, p.xi, p.mu_k, p.mu_s};
  const auto ts = reference::two_stop(op);
  if (!ts.exists) return r;
  const Scene scene = line_scene(p, Omega);
  const double T = 2 * pi / Omega;
  const double t_mid = std::fmod(ts.breakaway_phase / Omega + 0.5 * ts.slide_time, T);
  const auto y = reference::two_stop_state(op, ts, t_mid);
  orbits::OrbitOptions o;
  o.initial_guess = State{y[0], 0.0, y[1], 0.0};
  o.section_time = t_mid;
  if (!probe) o.transverse_sizes = {};
  o.samples = false;
  r.orbit = orbits::periodic_orbit(scene, o);
  if (!r.orbit.converged || r.orbit.multipliers.size() != 2) return r;
  r.Z = ts.stick_position;
  r.stick_fraction = r.orbit.stick_fraction;
  r.mu = r.orbit.multipliers[0].real();
  const auto half = orbits::period_map(scene, t_mid, r.orbit.section_state, 0.5 * T);
  if (!half.ok) return r;
  // G = (x -> -x) o P_half: its multiplier is the nonzero eigenvalue of -M_half, its trace
  r.mu_G = -(half.inline_block[0][0] + half.inline_block[1][1]);
  State minus = r.orbit.section_state;
  for (double& v : minus) v = -v;
  r.symmetry = dist(half.state, minus);
  r.mu_G_closed = next_stop_slope(p, Omega, r.Z);
  r.ok = true;
  return r;
}

struct Asymmetric {
  bool ok = false;
  double x_min = NAN, x_max = NAN; // over one period (samples)
  int sticks = 0;                  // stick intervals per period
  double mu = NAN, asymmetry = NAN, mirror_residual = NAN;
  orbits::PeriodicOrbit orbit;
};

// The asymmetric orbit beyond the flip: march from the (unstable) symmetric orbit pushed by dz,
// then Newton; its mirror image -P_half(s) is checked to be the other member of the pair.
Asymmetric asymmetric(const Params& p, double Omega, const Symmetric& sym, double dz, int periods) {
  Asymmetric a;
  const Scene scene = line_scene(p, Omega);
  const double T = 2 * pi / Omega, t_s = sym.orbit.section_time;
  Scene m = orbits::time_shifted(scene, t_s);
  m.start = sym.orbit.section_state;
  m.start[0] += dz;
  m.run.duration = periods * T;
  SolveOptions so;
  so.record_from = periods * T;
  const Solution sol = solve(m, so);
  if (!sol.ok()) return a;
  orbits::OrbitOptions o;
  o.initial_guess = sol.samples.back().state;
  o.section_time = t_s;
  o.transverse_sizes = {};
  a.orbit = orbits::periodic_orbit(scene, o);
  if (!a.orbit.converged || a.orbit.multipliers.empty()) return a;
  a.mu = a.orbit.multipliers[0].real();
  const auto half = orbits::period_map(scene, t_s, a.orbit.section_state, 0.5 * T);
  State mirror = half.state;
  for (double& v : mirror) v = -v;
  a.asymmetry = dist(mirror, a.orbit.section_state);
  const auto back = orbits::period_map(scene, t_s, mirror, T);
  a.mirror_residual = dist(back.state, mirror);
  a.sticks = static_cast<int>(a.orbit.stick_intervals.size());
  for (const Sample& q : a.orbit.samples) {
    a.x_min = std::isnan(a.x_min) ? q.state[0] : std::min(a.x_min, q.state[0]);
    a.x_max = std::isnan(a.x_max) ? q.state[0] : std::max(a.x_max, q.state[0]);
  }
  a.ok = true;
  return a;
}

// The unsymmetric pair of two-stop orbits below a subcritical flip: the closed form first (a root
// Z_a != Z* of g(g(Z)) = Z, found by scanning down from Z* and bisecting), then the orbit solver
// from the closed-form state in the middle of the slide from -Z_a.
struct Pair {
  bool closed_form = false, ok = false;
  double Z_a = NAN, Z_b = NAN;             // closed form: stuck at -Z_a, then at +Z_b = g(Z_a)
  double F_min = NAN;                      // min over both stops of F_in + mu_s (>= 0: both stick)
  double mu_closed = NAN;                  // g'(Z_a) g'(Z_b): the period map's nonzero multiplier
  double mu = NAN;                         // the orbit solver's
  double start_error = NAN;                // |s* - closed-form state at the section|
  double Z_a_orbit = NAN, Z_b_orbit = NAN; // the orbit's stick positions (marching from s*)
  double asymmetry = NAN, mirror_residual = NAN;
  orbits::PeriodicOrbit orbit;
};

Pair unsymmetric_pair(const Params& p, double Omega, double Z_star, bool orbit) {
  Pair r;
  const auto h = [&](double Z) { return next_stop(p, Omega, next_stop(p, Omega, Z)) - Z; };
  // g o g - id is decreasing through Z* below the flip (g'(Z*)^2 < 1): positive just below Z*
  double hi = Z_star - 5e-4, lo = NAN;
  if (!(h(hi) > 0.0)) return r;
  for (double Z = hi - 5e-4; Z > Z_star - 0.5; Z -= 5e-4) {
    const double v = h(Z);
    if (!std::isfinite(v)) return r;
    if (v < 0.0) {
      lo = Z;
      break;
    }
    hi = Z;
  }
  if (!std::isfinite(lo)) return r;
  for (int it = 0; it < 60 && hi - lo > 1e-14; ++it) {
    const double m = 0.5 * (lo + hi);
    (h(m) > 0.0 ? hi : lo) = m;
  }
  r.Z_a = 0.5 * (lo + hi);
  const StopToStop a = stop_to_stop(p, Omega, r.Z_a);
  r.Z_b = a.Z_next;
  const StopToStop b = stop_to_stop(p, Omega, r.Z_b);
  r.F_min = std::min(a.F_in_at_stop, b.F_in_at_stop) + p.mu_s;
  r.mu_closed = next_stop_slope(p, Omega, r.Z_a) * next_stop_slope(p, Omega, r.Z_b);
  r.closed_form = true;
  if (!orbit) return r;
  const Scene scene = line_scene(p, Omega);
  const double T = 2 * pi / Omega;
  const reference::Slide slide(1.0, Omega, p.xi, p.mu_k, 1.0, a.theta_b, {-r.Z_a, 0.0});
  const double tau_m = 0.5 * a.slide_time;
  const auto y = slide.state(tau_m);
  const State guess{y[0], 0.0, y[1], 0.0};
  orbits::OrbitOptions o;
  o.initial_guess = guess;
  o.section_time = std::fmod(a.theta_b / Omega + tau_m, T);
  o.transverse_sizes = {};
  o.samples = false;
  r.orbit = orbits::periodic_orbit(scene, o);
  if (!r.orbit.converged || r.orbit.multipliers.size() != 2) return r;
  r.mu = r.orbit.multipliers[0].real();
  // Newton takes no step when the closed-form state already meets the residual tolerance: the
  // residual |P(s) - s| of the orbit solver's map at it is then the comparison that can fail
  r.start_error = std::max(dist(r.orbit.section_state, guess), r.orbit.residual);
  std::vector<double> Z;
  for (const StickInterval& k : r.orbit.stick_intervals) Z.push_back(k.position.x);
  if (Z.size() != 2) return r;
  r.Z_a_orbit = -*std::min_element(Z.begin(), Z.end());
  r.Z_b_orbit = *std::max_element(Z.begin(), Z.end());
  const double t_s = r.orbit.section_time;
  const auto half = orbits::period_map(scene, t_s, r.orbit.section_state, 0.5 * T);
  State mirror = half.state;
  for (double& v : mirror) v = -v;
  r.asymmetry = dist(mirror, r.orbit.section_state);
  r.mirror_residual = dist(orbits::period_map(scene, t_s, mirror, T).state, mirror);
  r.ok = half.ok;
  return r;
}

} // namespace

int reproduce_shaw(const ReproOptions& options) {
  Results res(
      "shaw", "Beyond the paper: Shaw's symmetric two-stop orbits lose stability",
      "Shaw (J. Sound Vib. 108, 1986): for mu_s > mu_k the symmetric motions with two stops per "
      "period can be unstable, and pairs of unsymmetric motions are born at the bifurcation "
      "points. The 1-D oscillator x'' + xi x' + x + F_f = cos(Omega t), exact law.",
      "We follow the symmetric two-stop orbit across Omega with the orbit solver, compute the "
      "multiplier mu_G of its half-period map (with the reflection) and find where it passes -1; "
      "beyond, we look for the unsymmetric pair and check that it is a pitchfork.",
      options);
  const Params P{0.1, 0.3, 0.6}, P2{0.1, 0.3, 0.45};
  res.assumption("parameters", "beta 1, xi 0.1, mu_k 0.3, mu_s 0.6 (and mu_s 0.45)",
                 "Shaw's exact values are not used here; mu_s/mu_k = 2 is a clear case of "
                 "mu_s > mu_k with light viscous damping.",
                 "The second set (mu_s/mu_k = 1.5) shows how the flip moves with mu_s.");
  const double step = options.full ? 0.0025 : 0.0125;
  DataFile d(res.out() / "shaw.dat");
  json table = json::array();
  int converged = 0, total = 0;
  double worst_sym = 0.0, worst_closed = 0.0, worst_square = 0.0;
  // per parameter set: (last Omega with mu_G > -1, first below), NaN when mu_G stays above -1
  std::vector<std::pair<double, double>> flip_bracket;
  std::vector<int> blocks;
  for (const Params* q : {&P, &P2}) {
    blocks.push_back(d.block("symmetric two-stop orbits, mu_s " + fmt(q->mu_s),
                             "Omega Z mu_G mu_G_closed_form mu stick_fraction"));
    double last_Omega = NAN, last_mu = NAN;
    bool bracketed = false;
    flip_bracket.push_back({NAN, NAN});
    for (double Om = 0.05; Om <= 1.0 + 1e-9; Om += step) {
      const Symmetric s = symmetric(*q, Om);
      if (!s.ok) continue;
      ++total;
      converged += s.orbit.converged ? 1 : 0;
      worst_sym = std::max(worst_sym, s.symmetry);
      worst_closed = std::max(worst_closed, std::abs(s.mu_G - s.mu_G_closed));
      worst_square = std::max(worst_square, std::abs(s.mu - s.mu_G * s.mu_G));
      d.row({Om, s.Z, s.mu_G, s.mu_G_closed, s.mu, s.stick_fraction});
      table.push_back({{"mu_s", q->mu_s},
                       {"Omega", Om},
                       {"Z", s.Z},
                       {"mu_G", s.mu_G},
                       {"mu_G_closed_form", s.mu_G_closed},
                       {"mu", s.mu},
                       {"stick_fraction", s.stick_fraction},
                       {"stable", s.orbit.stable}});
      if (!bracketed && std::isfinite(last_mu) && last_mu > -1.0 && s.mu_G < -1.0) {
        flip_bracket.back() = {last_Omega, Om};
        bracketed = true;
      }
      last_Omega = Om;
      last_mu = s.mu_G;
    }
  }
  res.extra()["symmetric_orbits"] = table;
  res.check("shaw_symmetric_orbits_converged", converged, total, 0.0, Kind::quantitative,
            "Newton from the closed-form orbit (reference::two_stop) at every Omega where it "
            "exists: " +
                std::to_string(total) + " orbits");
  // the 1-D solver's closed-form slides: round-off (measured <= 1.3e-14)
  res.check_at_most("shaw_symmetric_half_map", worst_sym, 1e-12, Kind::quantitative,
                    "max |P_half(s*) + s*|: the refined orbits are symmetric");
  // central differences (h = 1e-6) of the closed-form stop-to-stop map: truncation ~1e-12, the
  // map's round-off / h ~ 1e-10 (measured <= 2e-9: the slide's stop time to ~1e-15)
  const bool mu_G_ok = res.check_at_most(
      "shaw_mu_G_against_the_closed_form_map", worst_closed, 1e-7, Kind::quantitative,
      "max |mu_G (orbit solver: -trace of the half map's in-line block) - dZ'/dZ "
      "(differences of the closed-form stop-to-stop map)|");
  res.check_at_most("shaw_period_multiplier_is_mu_G_squared", worst_square, 1e-12,
                    Kind::quantitative, "max |mu - mu_G^2|: P = G o G");
  const bool loses =
      res.check_true("shaw_symmetric_orbit_loses_stability", std::isfinite(flip_bracket[0].first),
                     Kind::claim, "mu_G passes below -1 inside the Omega scan (mu_s 0.6)");
  double Omega_star = NAN;
  bool flip_ok = false;
  // the flip by bisection of mu_G + 1 in Omega (to 1e-11)
  const auto flip_of = [&](const Params& q, std::pair<double, double> br) {
    double a = br.first, b = br.second;
    for (int it = 0; it < 40 && b - a > 1e-11; ++it) {
      const double m = 0.5 * (a + b);
      const Symmetric s = symmetric(q, m);
      if (!s.ok) break;
      (s.mu_G > -1.0 ? a : b) = m;
    }
    return 0.5 * (a + b);
  };
  double Omega_star_2 = NAN; // mu_s 0.45
  if (std::isfinite(flip_bracket[1].first)) {
    Omega_star_2 = flip_of(P2, flip_bracket[1]);
    res.extra()["Omega_star_mu_s_0.45"] = Omega_star_2;
    res.note("mu_s 0.45: flip of the symmetric orbit at Omega = " + fmt(Omega_star_2, 10));
  }
  if (loses) {
    Omega_star = flip_of(P, flip_bracket[0]);
    const Symmetric s = symmetric(P, Omega_star);
    flip_ok = res.check("shaw_flip_mu_G", s.mu_G, -1.0, 1e-8, Kind::quantitative,
                        "mu_G at the bisected Omega* = " + fmt(Omega_star, 10) +
                            " (to 1e-11): the flip of G, a pitchfork of P");
    res.extra()["Omega_star"] = Omega_star;
    res.note("flip of the symmetric orbit at Omega* = " + fmt(Omega_star, 10));
  }

  // Below Omega*: the unsymmetric pair of two-stop orbits that the flip of G gives birth to. The
  // closed-form map decides where it is; the orbit solver refines it and gives its multiplier.
  bool pair_ok = false, sqrt_ok = false, far_ok = false;
  double Omega_border = NAN;
  int ib = -1, ic = -1, ibranch = -1;
  if (loses) {
    ib = d.block("unsymmetric two-stop pairs below Omega*, mu_s 0.6",
                 "Omega Omega*-Omega Z_symmetric Z_a Z_b mu mu_closed_form");
    std::vector<double> dO, gap;
    json pairs = json::array();
    double worst_fp = 0.0, worst_mu = 0.0, worst_Z = 0.0, worst_mirror = 0.0;
    double least_asym = INFINITY, least_mu = INFINITY, least_F = INFINITY;
    int found = 0;
    const std::vector<double> deltas{2.5e-5, 5e-5, 1e-4, 2e-4};
    for (const double delta : deltas) {
      const double Om = Omega_star - delta;
      const Symmetric s = symmetric(P, Om);
      if (!s.ok) continue;
      const Pair q = unsymmetric_pair(P, Om, s.Z, true);
      if (!q.ok) continue;
      ++found;
      worst_fp = std::max(worst_fp, q.start_error);
      worst_mu = std::max(worst_mu, std::abs(q.mu - q.mu_closed) / q.mu_closed);
      worst_Z = std::max({worst_Z, std::abs(q.Z_a_orbit - q.Z_a), std::abs(q.Z_b_orbit - q.Z_b)});
      worst_mirror = std::max(worst_mirror, q.mirror_residual);
      least_asym = std::min(least_asym, q.asymmetry);
      least_mu = std::min(least_mu, q.mu);
      least_F = std::min(least_F, q.F_min);
      d.row({Om, delta, s.Z, q.Z_a, q.Z_b, q.mu, q.mu_closed});
      pairs.push_back({{"Omega", Om},
                       {"Z_symmetric", s.Z},
                       {"Z_a", q.Z_a},
                       {"Z_b", q.Z_b},
                       {"mu", q.mu},
                       {"mu_closed_form", q.mu_closed},
                       {"asymmetry", q.asymmetry},
                       {"stick_margin", q.F_min},
                       {"stable", q.orbit.stable}});
      dO.push_back(delta);
      gap.push_back(q.Z_b - q.Z_a);
    }
    res.extra()["unsymmetric_pairs_below_Omega_star"] = pairs;
    const int n = static_cast<int>(deltas.size());
    res.check("shaw_pair_found", found, n, 0.0, Kind::quantitative,
              "at Omega* - (2.5e-5, 5e-5, 1e-4, 2e-4): a root Z_a != Z* of g(g(Z)) = Z (closed "
              "form) and the orbit solver converged from it");
    if (found == n) {
      // the orbit solver from the closed-form state: both are the 1-D closed-form flow (round-off,
      // measured <= 1e-13); the bisection of Z_a to 1e-14 and Newton's residual tolerance 1e-12
      res.check_at_most(
          "shaw_pair_fixed_point_against_the_closed_form", worst_fp, 1e-10, Kind::quantitative,
          "max over the pairs of |s* - s_c| and |P(s*) - s*|, s_c the closed-form state mid-slide");
      res.check_at_most("shaw_pair_stick_positions", worst_Z, 1e-10, Kind::quantitative,
                        "max |stick positions of a march from s* - (Z_a, Z_b) of the closed form|");
      // the product of two difference quotients, each to ~1e-9
      res.check_at_most("shaw_pair_multiplier_against_the_closed_form", worst_mu, 1e-7,
                        Kind::quantitative,
                        "max |mu - g'(Z_a) g'(Z_b)| / mu: the orbit solver's multiplier against "
                        "differences of the closed-form map");
      res.check_at_least("shaw_pair_both_stops_stick", least_F, 0.0, Kind::quantitative,
                         "min (F_in + mu_s) at the two stops: |F_in| <= mu_s, the mass sticks");
      res.check_at_least("shaw_pair_not_symmetric", least_asym, 1e-3, Kind::quantitative,
                         "min |-P_half(s*) - s*| (0 for a symmetric orbit)");
      res.check_at_most("shaw_pair_mirror_is_a_fixed_point", worst_mirror, 1e-10,
                        Kind::quantitative, "max |P(m) - m| for the mirror image m = -P_half(s*)");
      const bool unstable =
          res.check_at_least("shaw_pair_unstable", least_mu, 1.0 + 1e-6, Kind::quantitative,
                             "min mu over the pairs: > 1, a saddle (the flip is subcritical)");
      // a flip of G: Z_b - Z_a ~ c sqrt(Omega* - Omega) (1 + O(Omega* - Omega)); the slope of
      // the fit over 2.5e-5 ... 2e-4 is 0.5 to O(2e-4 / 1.3e-3), the distance to the border
      const double slope = fit_order(dO, gap);
      res.extra()["pair_split_slope"] = slope;
      sqrt_ok = res.check("shaw_pair_split_square_root", slope, 0.5, 0.05, Kind::quantitative,
                          "log-log slope of Z_b - Z_a against Omega* - Omega");
      pair_ok = unstable && least_F >= 0.0 && least_asym >= 1e-3 && worst_mirror <= 1e-10 &&
                worst_mu <= 1e-7;
    }
    // The pair ends where one of its stops stops sticking (F_in + mu_s = 0): bisect in Omega on
    // the closed form (no orbit solver), from Omega* - 2e-4 (both stick) down to where it fails.
    {
      auto margin = [&](double Om) -> double {
        const Symmetric s = symmetric(P, Om);
        if (!s.ok) return NAN;
        return unsymmetric_pair(P, Om, s.Z, false).F_min;
      };
      double hi = Omega_star - 2e-4, lo = NAN;
      for (double Om = hi - 2.5e-4; Om > Omega_star - 0.01; Om -= 2.5e-4) {
        const double m = margin(Om);
        if (!(m >= 0.0)) {
          lo = Om;
          break;
        }
        hi = Om;
      }
      if (std::isfinite(lo)) {
        for (int it = 0; it < 30 && hi - lo > 1e-9; ++it) {
          const double m = 0.5 * (lo + hi);
          (margin(m) >= 0.0 ? hi : lo) = m;
        }
        Omega_border = hi;
        res.extra()["Omega_pair_border"] = Omega_border;
        res.note("the unsymmetric two-stop pair exists for Omega in (" + fmt(Omega_border, 8) +
                 ", Omega*): below, one of its stops no longer sticks");
        // the branch for the figure, closed form only (no check reads it)
        ibranch = d.block("the unsymmetric pair's branch (closed form), mu_s 0.6", "Omega Z_a Z_b");
        for (int k = 0; k <= 40; ++k) {
          const double Om = Omega_border + (Omega_star - 1e-6 - Omega_border) * k / 40.0;
          const Symmetric s = symmetric(P, Om);
          if (!s.ok) continue;
          const Pair q = unsymmetric_pair(P, Om, s.Z, false);
          if (q.closed_form) d.row({Om, q.Z_a, q.Z_b});
        }
      }
    }

    // Beyond Omega*: a march from the unstable symmetric orbit lands on a distant orbit.
    ic = d.block("stable orbits reached by marching beyond Omega*, mu_s 0.6",
                 "Omega Omega-Omega* Z_symmetric x_min x_max sticks_per_period mu");
    json far = json::array();
    far_ok = true;
    for (const double delta : {0.0025, 0.005, 0.01, 0.02}) {
      const double Om = Omega_star + delta;
      const Symmetric s = symmetric(P, Om);
      if (!s.ok) {
        far_ok = false;
        continue;
      }
      const Asymmetric a = asymmetric(P, Om, s, 1e-3, 200);
      const bool good =
          a.ok && a.asymmetry > 1e-3 && a.mirror_residual < 1e-10 && std::abs(a.mu) < 1.0 - 1e-6;
      far_ok = far_ok && good;
      d.row({Om, delta, s.Z, a.x_min, a.x_max, static_cast<double>(a.sticks), a.mu});
      far.push_back({{"Omega", Om},
                     {"Z_symmetric", s.Z},
                     {"x_min", a.x_min},
                     {"x_max", a.x_max},
                     {"sticks_per_period", a.sticks},
                     {"mu", a.mu},
                     {"asymmetry", a.asymmetry},
                     {"mirror_residual", a.mirror_residual},
                     {"converged", a.orbit.converged}});
    }
    res.extra()["stable_orbits_beyond_Omega_star"] = far;
    far_ok = res.check_true("shaw_beyond_the_flip_stable_unsymmetric", far_ok, Kind::quantitative,
                            "at Omega* + (0.0025 ... 0.02): a 200-period march from the "
                            "symmetric orbit pushed by 1e-3 ends on an orbit that is not "
                            "symmetric (|-P_half(s) - s| > 1e-3), stable (|mu| < 1 - 1e-6), "
                            "whose mirror image is a fixed point of P (residual < 1e-10)");
    // the march from the symmetric orbit: the perturbation grows by mu^5 per five periods
    const double Om = Omega_star + 0.02;
    const Symmetric s = symmetric(P, Om);
    Scene m = orbits::time_shifted(line_scene(P, Om), s.orbit.section_time);
    m.start = s.orbit.section_state;
    m.start[0] += 1e-7;
    m.run.duration = 10 * s.orbit.period;
    const Solution sol = solve(m);
    const double d5 = dist(interpolate(sol, 5 * s.orbit.period), s.orbit.section_state);
    const double d10 = dist(interpolate(sol, 10 * s.orbit.period), s.orbit.section_state);
    res.check("shaw_march_leaves_the_symmetric_orbit", d10 / d5 / std::pow(s.mu, 5), 1.0, 5e-3,
              Kind::quantitative,
              "(d10/d5)/mu^5 from a 1e-7 push at Omega* + 0.02 (mu = " + fmt(s.mu, 6) + ")");
  }

  // off the line (2-D): the symmetric orbit's stops do not stick
  {
    const Symmetric s = symmetric(P, 0.55, true);
    res.check_true("shaw_off_the_line_no_stick", s.ok && !s.orbit.transverse_continuous,
                   Kind::quantitative,
                   "2-D: a transverse perturbation of any size (1e-2 ... 1e-8) moves the state by "
                   "O(1) after a period at Omega 0.55 (the stops have mu_k < |F_in| < mu_s: off "
                   "the line the velocity turns towards F_in and the mass slides back)");
    if (s.ok && !s.orbit.transverse.empty())
      res.extra()["two_d_displacement_at_Omega_0.55"] = s.orbit.transverse.front().displacement;
  }
  d.write();

  // a time series: symmetric (unstable) against one unsymmetric orbit at Omega* + 0.02
  if (loses) {
    const double Om = Omega_star + 0.02;
    const Symmetric s = symmetric(P, Om);
    const Asymmetric a = asymmetric(P, Om, s, 1e-3, 200);
    DataFile ts(res.out() / "shaw_orbits.dat");
    ts.block("one period from the window start: symmetric and unsymmetric", "t x_sym x_asym");
    const Scene sc = line_scene(P, Om);
    Scene s1 = sc, s2 = sc;
    s1.start = s.orbit.fixed_point;
    s2.start = a.orbit.fixed_point;
    s1.run.duration = s2.run.duration = s.orbit.period;
    const Solution o1 = solve(s1), o2 = solve(s2);
    for (int k = 0; k <= 400; ++k) {
      const double t = s.orbit.period * k / 400.0;
      ts.row({t, interpolate(o1, t)[0], interpolate(o2, t)[0]});
    }
    ts.write();
  }
  std::ostringstream gp;
  gp << "set multiplot layout 1,3 title \"Shaw's two-stop orbits, {/Symbol x} = 0.1, "
        "{/Symbol m}_k = 0.3\"\nset grid\nset key bottom left font ',8'\n"
     << "set title 'half-period multiplier {/Symbol m}_G'\nset xlabel '{/Symbol W}'\n"
     << "plot 'shaw.dat' index " << blocks[0]
     << " u 1:3 w lp pt 7 ps 0.6 t '{/Symbol m}_s = 0.6', '' index " << blocks[0]
     << " u 1:4 w p pt 6 ps 1.2 t 'closed-form map', '' index " << blocks[1]
     << " u 1:3 w lp pt 5 ps 0.6 t '{/Symbol m}_s = 0.45', -1 w l dt 2 lc 'black' t 'flip'\n"
     << "set title 'stops near the flip'\nset key top left\n"
     << "set xrange [" << Omega_star - 0.004 << ":" << Omega_star + 0.022 << "]\n"
     << "set arrow from " << Omega_star << ", graph 0 to " << Omega_star
     << ", graph 1 nohead dt 3\n"
     << "plot 'shaw.dat' index " << blocks[0] << " u 1:2 w l t 'symmetric Z'";
  if (ibranch >= 0)
    gp << ", '' index " << ibranch << " u 1:2 w l lc 'gray' t 'pair (closed form)', '' index "
       << ibranch << " u 1:3 w l lc 'gray' notitle";
  if (ib >= 0)
    gp << ", '' index " << ib << " u 1:4 w lp pt 7 ps 0.6 t 'unstable pair: Z_a', '' index " << ib
       << " u 1:5 w lp pt 7 ps 0.6 t 'unstable pair: Z_b'";
  if (ic >= 0)
    gp << ", '' index " << ic << " u 1:5 w lp pt 5 ps 0.6 t 'stable far orbit: max x', '' index "
       << ic << " u 1:(-$4) w lp pt 5 ps 0.6 t 'stable far orbit: -min x'";
  gp << "\nunset arrow\nset xrange [*:*]\n"
     << "set title 'x(t), {/Symbol W}* + 0.02'\nset xlabel 't'\nset key top right\n"
     << "plot 'shaw_orbits.dat' u 1:2 w l t 'symmetric (unstable)', '' u 1:3 w l t "
        "'unsymmetric (stable)'\n";
  render(res, "shaw", gp.str(), 1500, 480,
         "Left: the half-period multiplier mu_G of the symmetric two-stop orbit against Omega "
         "(orbit solver, and the closed-form stop-to-stop map's derivative); the symmetric orbit "
         "is unstable below -1. Middle: near the flip Omega* (dotted), the symmetric orbit's "
         "stick position Z, the stick positions of the unstable unsymmetric pair below Omega* "
         "(a subcritical flip) and the turning positions of the stable unsymmetric orbit that a "
         "march reaches beyond Omega* (one stick per period). Right: the unstable symmetric "
         "orbit and that stable unsymmetric one at Omega* + 0.02.");
  // the verdicts are computed from the checks each claim names
  const bool unstable_ok = loses && flip_ok && mu_G_ok;
  res.claim(
      {"Symmetric motions with two stops per period can be unstable",
       "Shaw (1986)",
       unstable_ok ? "the half-period multiplier passes -1 at Omega* = " + fmt(Omega_star, 8) +
                         " (xi 0.1, mu_k 0.3, mu_s 0.6); unstable beyond, up to where the "
                         "symmetric two-stop orbit ceases to exist (stick fraction -> 0)"
                   : "no flip found in the scan",
       "mu_G from the variational (saltation) monodromy, against the closed-form map. With "
       "mu_s 0.45 the flip is at Omega " +
           (std::isfinite(Omega_star_2) ? fmt(Omega_star_2, 8) : std::string("(none found)")) +
           ", also shortly before the symmetric orbit ceases to exist.",
       {"shaw_symmetric_orbit_loses_stability", "shaw_flip_mu_G",
        "shaw_mu_G_against_the_closed_form_map"}});
  const bool born_ok = pair_ok && sqrt_ok;
  res.claim(
      {"Pairs of unsymmetric motions are born at the bifurcation points",
       "Shaw (1986)",
       born_ok ? "a pair of unsymmetric two-stop orbits (mirror images) is born at Omega*, "
                 "splitting like sqrt(Omega* - Omega) on the side where the symmetric orbit "
                 "is stable: the flip is subcritical and the pair is unstable (saddles). It "
                 "ends at Omega " +
                     fmt(Omega_border, 8) +
                     " where one of its stops no longer sticks. Beyond Omega* the motion "
                     "jumps to a distant stable unsymmetric orbit with one stick per period" +
                     (far_ok ? "" : " (not confirmed: see shaw_beyond_the_flip_stable_unsymmetric)")
               : "not found",
       "At these parameters the pair born at the flip is unstable; whether Shaw's parameters "
       "give a supercritical flip is not tested here.",
       {"shaw_pair_found", "shaw_pair_multiplier_against_the_closed_form",
        "shaw_pair_both_stops_stick", "shaw_pair_not_symmetric",
        "shaw_pair_mirror_is_a_fixed_point", "shaw_pair_unstable", "shaw_pair_split_square_root"}});
  return res.finish();
}

} // namespace coulomb2d::repro
