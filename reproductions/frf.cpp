// frf (issue 16): frequency responses by continuation (coulomb2d::continuation), checked against
// the closed forms of the system:
//  - Fig. 5 (left)'s rotating force (beta 0.5 on both axes, phi_y = pi/2, xi 1, mu_s = mu_k 0.4;
//    exact law): the circle of radius A(Omega), lag delta(Omega) and closed-form multipliers
//    (reference circle, circle_floquet) exists for every Omega (beta > mu_k), so the branch is
//    the circle from Omega 0.1 to 3;
//  - a 1-D Den Hartog case (beta 1, xi 0.5, mu_s = mu_k 0.4): non-stop where Den Hartog's
//    solution exists (amplitude X0, lag psi, in-line det of den_hartog_floquet), two stops below
//    the Omega where his boundary (reference boundary) equals mu/beta = 0.4: the continuation's
//    stop-count special point against that crossing;
//  - Shaw's symmetric two-stop orbit (1-D, xi 0.1, mu_k 0.3, mu_s 0.6), which loses stability
//    (a real multiplier through +1: mu_G = -1 of the half-period map) at the Omega where the
//    closed-form stop-to-stop map has slope -1; drawn dashed beyond.
// Every amplitude, lag, multiplier and dissipation is read from the orbit's samples and
// monodromy, the closed forms share no code with them.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include "coulomb2d/continuation/orbit_branch.hpp"
#include "coulomb2d/reference/circle.hpp"
#include "coulomb2d/reference/circle_floquet.hpp"
#include "coulomb2d/reference/den_hartog.hpp"
#include "coulomb2d/reference/den_hartog_boundary.hpp"
#include "coulomb2d/reference/den_hartog_floquet.hpp"
#include "coulomb2d/reference/linear_flow.hpp"
#include "coulomb2d/reference/two_stop.hpp"
#include "figures.hpp"

namespace coulomb2d::repro {

namespace {

constexpr double pi = std::numbers::pi;

double wrap(double a) { // to (-pi, pi]
  a = std::fmod(a, 2 * pi);
  if (a > pi) a -= 2 * pi;
  if (a <= -pi) a += 2 * pi;
  return a;
}

Scene line_scene(double Omega, double xi, double mu_k, double mu_s) {
  Scene s;
  s.title = "1-D oscillator";
  s.system.xi_x = xi;
  s.system.xi_y = xi;
  s.system.mu_s = mu_s;
  s.system.mu_k = mu_k;
  s.forcing.x = AxisForcing::harmonic(1.0, Omega, 0.0);
  s.run.model = Model::exact;
  return s;
}

reference::OscillatorParameters params(double Omega, double xi, double mu_k, double mu_s) {
  reference::OscillatorParameters p;
  p.beta = 1.0;
  p.Omega = Omega;
  p.xi = xi;
  p.mu_k = mu_k;
  p.mu_s = mu_s;
  return p;
}

// The slope g'(Z) of the closed-form half-period map of the symmetric two-stop orbit (stuck at
// -Z, breakaway where beta cos(theta) + Z = mu_s, slide to the first zero of x', reflected),
// central differences h = 1e-6 (truncation ~1e-12, round-off ~1e-9).
double half_map_slope(double Omega, double xi, double mu_k, double mu_s) {
  const double Z = reference::two_stop(params(Omega, xi, mu_k, mu_s)).stick_position;
  const auto next = [&](double z) {
    const double theta = 2 * pi - std::acos(mu_s - z);
    const reference::Slide slide(1.0, Omega, xi, mu_k, 1.0, theta, {-z, 0.0});
    return slide.state(reference::first_velocity_zero(slide, 1.5 * pi / Omega))[0];
  };
  const double h = 1e-6;
  return (next(Z + h) - next(Z - h)) / (2 * h);
}

// A branch's points into a block: Omega, amplitude if stable, amplitude if not, stops.
int branch_block(DataFile& d, const std::string& name, const continuation::OrbitBranch& b,
                 bool radius) {
  const int k = d.block(name, "Omega amplitude_stable amplitude_unstable stops_per_period "
                              "spectral_radius");
  for (std::size_t i = 0; i < b.points.size(); ++i) {
    const auto& p = b.points[i];
    const double a = radius ? p.max_radius : p.max_abs_x;
    // the point where stability changes is in both curves, so that they meet
    const bool next_differs = i + 1 < b.points.size() && b.points[i + 1].stable != p.stable;
    const bool prev_differs = i > 0 && b.points[i - 1].stable != p.stable;
    const bool both = next_differs || prev_differs;
    d.row({p.param, p.stable || both ? a : NAN, !p.stable || both ? a : NAN, p.stops_per_period,
           p.spectral_radius});
  }
  return k;
}

int special_block(DataFile& d, const std::string& name, const continuation::OrbitBranch& b,
                  bool radius) {
  const int k = d.block(name, "Omega amplitude kind(0 stop_count, 1 multiplier, 2 fold)");
  for (const auto& s : b.special_points) {
    const auto& p = b.points[s.after]; // amplitude of the point before (drawn at s.param)
    d.row({s.param, radius ? p.max_radius : p.max_abs_x,
           s.kind == "stop_count" ? 0.0
           : s.kind == "fold"     ? 2.0
                                  : 1.0});
  }
  return k;
}

json branch_summary(const continuation::OrbitBranch& b) {
  json sp = json::array();
  for (const auto& s : b.special_points)
    sp.push_back({{"kind", s.kind},
                  {"param", s.param},
                  {"bracket", s.bracket},
                  {"resolved", s.resolved},
                  {"stops_before", s.stops_before},
                  {"stops_after", s.stops_after}});
  return {{"complete", b.complete}, {"message", b.message},     {"points", b.points.size()},
          {"special_points", sp},   {"rhs_calls", b.rhs_calls}, {"seconds", b.seconds}};
}

} // namespace

int reproduce_frf(const ReproOptions& options) {
  Results res("frf", "Frequency responses by continuation",
              "Frequency responses of the rotating-force oscillator of Fig. 5 (left) and of the "
              "1-D oscillator (Den Hartog; Shaw's two-stop orbits) over Omega, followed by "
              "pseudo-arclength continuation of the periodic orbit (exact law), with the "
              "stability from its Floquet multipliers.",
              "Each branch is continued from a Newton solution at its first Omega; every point is "
              "compared with the closed form where one exists (the circle's radius, lag and "
              "multipliers; Den Hartog's amplitude, lag and in-line determinant), and the special "
              "points (stop-count changes, multipliers crossing the unit circle) with the closed "
              "forms' own crossings.",
              options);
  const double step = options.full ? 0.02 : 0.1;
  res.assumption(
      "continuation step", step,
      "the largest step along the branch (arclength in state and Omega); the closed-form "
      "checks hold at every point, whatever the step",
      "--full takes 0.02: five times the points, the same checks");
  res.assumption("model", "exact (rtol 1e-12, the exact law's default)",
                 "Fig. 5's scene file runs Xia's model; the closed forms are the exact law's",
                 "none: the closed forms are exact");
  DataFile d(res.out() / "frf.dat");

  // ---- Fig. 5 (left): the rotating force ------------------------------------------------------
  const Scene f5 = with_model(load_scene(options, "fig5_left.toml"), Model::exact);
  const double beta = f5.forcing.x.harmonics().front().beta;
  const double phi_y = f5.forcing.y.harmonics().front().phi;
  const double xi = f5.system.xi_x, mu = f5.system.mu_k;
  continuation::OrbitBranchOptions o5;
  o5.from = 0.1;
  o5.to = 3.0;
  o5.step = step;
  const auto circle = continuation::continue_orbits(
      [&](double Om) {
        Scene s = f5;
        s.forcing.x = AxisForcing::harmonic(beta, Om, 0.0);
        s.forcing.y = AxisForcing::harmonic(beta, Om, phi_y);
        return s;
      },
      o5);
  res.check_true("frf_circle_branch_complete", circle.complete, Kind::quantitative,
                 "the branch reached Omega 3" + (circle.complete ? "" : ": " + circle.message));
  double e_r = 0, e_lag = 0, e_mu = 0, e_diss = 0, e_bal = 0;
  bool all_stable = true, closed_stable = true;
  for (const auto& p : circle.points) {
    const auto c = reference::rotating_circle(beta, p.param, xi, mu, f5.system.mu_s);
    const auto f = reference::circle_floquet(beta, p.param, xi, mu);
    e_r = std::max(e_r, std::abs(std::hypot(p.section_state[0], p.section_state[1]) - c.radius));
    e_lag = std::max(e_lag, std::abs(wrap(p.phase - c.phase)));
    for (std::size_t i = 0; i < 4 && i < p.multipliers.size(); ++i)
      e_mu = std::max(e_mu, std::abs(std::abs(p.multipliers[i]) - std::abs(f.multipliers[i])));
    if (p.multipliers.size() != 4) e_mu = INFINITY;
    e_diss = std::max(e_diss, std::abs(p.dissipation_per_period - mu * 2 * pi * c.radius));
    e_bal = std::max(e_bal, std::abs(p.energy_residual));
    all_stable = all_stable && p.stable;
    closed_stable = closed_stable && std::abs(f.multipliers[0]) < 1.0;
  }
  // measured at the default step: radius 7.6e-13, lag 2.8e-10, |mu| 1.9e-14, dissipation
  // 1.9e-13, balance 3.7e-14 (tests/continuation); the bounds within ~100x
  const std::string n5 = std::to_string(circle.points.size()) + " points";
  res.check_at_most("frf_circle_radius", e_r, 5e-11, Kind::quantitative,
                    "max | |q(t_s)| - A(Omega) | over " + n5 + " (reference circle)");
  res.check_at_most("frf_circle_lag", e_lag, 1e-9, Kind::quantitative,
                    "max |lag of x_max behind the force - delta(Omega)| (the maximum located as a "
                    "root of x' on the dense output)");
  res.check_at_most("frf_circle_multipliers", e_mu, 1e-12, Kind::quantitative,
                    "max ||mu_i| - |exp(l_i T)|| against circle_floquet (the rotating frame's "
                    "quartic)");
  res.check_at_most("frf_circle_dissipation", e_diss, 1e-11, Kind::quantitative,
                    "mu_k x slip path (from the samples) against mu_k 2 pi A");
  res.check_at_most("frf_circle_energy_balance", e_bal, 1e-12, Kind::quantitative,
                    "max |work - viscous - mu_k x slip path - dE| over a period");
  res.check_true("frf_circle_stability", all_stable == closed_stable && all_stable,
                 Kind::quantitative,
                 "every point stable by the orbit solver, as the closed-form multipliers say");
  res.check_true("frf_circle_no_special_points", circle.special_points.empty(), Kind::quantitative,
                 "the circle has no stops and no unit multiplier over Omega 0.1 ... 3");
  res.extra()["circle"] = branch_summary(circle);

  // ---- 1-D Den Hartog case -------------------------------------------------------------------
  const double xi1 = 0.5, mu1 = 0.4;
  continuation::OrbitBranchOptions o1;
  o1.from = 0.1;
  o1.to = 3.0;
  o1.step = step;
  const auto dh =
      continuation::continue_orbits([&](double Om) { return line_scene(Om, xi1, mu1, mu1); }, o1);
  res.check_true("frf_denhartog_branch_complete", dh.complete, Kind::quantitative,
                 "the branch reached Omega 3" + (dh.complete ? "" : ": " + dh.message));
  double e_amp = 0, e_psi = 0, e_det = 0, e_bal1 = 0;
  int nonstop = 0, mismatches = 0;
  bool dh_stable = true;
  for (const auto& p : dh.points) {
    const auto op = params(p.param, xi1, mu1, mu1);
    const auto ref = reference::den_hartog(op);
    if (ref.exists != (p.stops_per_period == 0.0)) ++mismatches;
    e_bal1 = std::max(e_bal1, std::abs(p.energy_residual));
    dh_stable = dh_stable && p.stable;
    if (!ref.exists || p.stops_per_period != 0.0) continue;
    ++nonstop;
    e_amp = std::max(e_amp, std::abs(p.max_abs_x - ref.amplitude));
    e_psi = std::max(e_psi, std::abs(wrap(p.phase - ref.phase)));
    const auto fl = reference::den_hartog_floquet(op);
    const double det =
        p.multipliers.size() == 2 ? std::real(p.multipliers[0] * p.multipliers[1]) : NAN;
    e_det = std::max(e_det, std::abs(det - fl.determinant) / fl.determinant);
  }
  const std::string n1 =
      std::to_string(nonstop) + " non-stop points of " + std::to_string(dh.points.size());
  res.check_at_most("frf_denhartog_amplitude", e_amp, 1e-11, Kind::quantitative,
                    "max |max|x| - X0| over " + n1 + " (measured 2e-13)");
  res.check_at_most("frf_denhartog_lag", e_psi, 1e-11, Kind::quantitative,
                    "max |lag of x_max - psi| (measured 1.1e-13)");
  res.check_at_most("frf_denhartog_inline_det", std::isfinite(e_det) ? e_det : INFINITY, 5e-10,
                    Kind::quantitative,
                    "relative |det of the in-line block - e^(-xi T) ((F_t - mu)/(F_t + mu))^2| "
                    "(den_hartog_floquet; measured 8.9e-12)");
  res.check("frf_denhartog_regime_mismatches", mismatches, 0, 0, Kind::quantitative,
            "points with stops where Den Hartog's solution exists, or none where it does not");
  res.check_at_most("frf_denhartog_energy_balance", e_bal1, 1e-10, Kind::quantitative,
                    "max |work - viscous - mu_k x slip path - dE| (measured 3.8e-12)");
  res.check_true("frf_denhartog_stable", dh_stable, Kind::quantitative,
                 "every point stable (in-line block: the 1-D oscillator)");
  // the stop-count change against the closed-form boundary crossing
  const continuation::OrbitSpecialPoint* change = nullptr;
  for (const auto& s : dh.special_points)
    if (s.kind == "stop_count") change = change ? change : &s;
  double crossing = NAN, e_change = INFINITY, bracket = INFINITY;
  if (change) {
    double lo = dh.points[change->after].param, hi = dh.points[change->after + 1].param;
    for (int k = 0; k < 100 && hi - lo > 1e-13; ++k) {
      const double m = 0.5 * (lo + hi);
      (reference::den_hartog_boundary(m, xi1) < mu1 ? lo : hi) = m;
    }
    crossing = 0.5 * (lo + hi);
    e_change = std::abs(change->param - crossing);
    bracket = change->bracket;
  }
  res.check_at_most("frf_denhartog_stop_change_bracket", bracket, 1e-8, Kind::quantitative,
                    "the stop-count change refined (bisection with the orbit solver on each side)");
  res.check_at_most("frf_denhartog_stop_change_vs_boundary", e_change,
                    std::isfinite(bracket) ? 0.5 * bracket + 1e-12 : 0.0, Kind::quantitative,
                    "against the Omega where den_hartog_boundary(Omega, 0.5) = 0.4 (" +
                        fmt(crossing, 12) + "), within half the bracket");
  res.check("frf_denhartog_special_points", static_cast<double>(dh.special_points.size()), 1, 0,
            Kind::quantitative, "one special point: two stops below, none above");
  res.extra()["denhartog"] = branch_summary(dh);

  // ---- Shaw's symmetric two-stop orbit -------------------------------------------------------
  continuation::OrbitBranchOptions os;
  os.from = 0.5;
  os.to = 0.62;
  os.step = step / 5;
  const auto shaw =
      continuation::continue_orbits([](double Om) { return line_scene(Om, 0.1, 0.3, 0.6); }, os);
  // Not a check: at the loss of stability the symmetric branch meets the unsymmetric pair (a
  // subcritical pitchfork, reproductions/shaw); the corrector may take either branch. Measured:
  // at step 0.02 it stays on the symmetric branch; at 0.004 (--full) it takes the pair, reports a
  // fold at Omega* (the pair turns back) and follows the (unstable) pair back to where one of its
  // stops ceases to stick (shaw: 0.5928196), where the branch stops with the reason.
  res.note("Shaw's branch: " +
           std::string(shaw.complete ? "complete" : "stopped: " + shaw.message));
  const continuation::OrbitSpecialPoint* loss = nullptr;
  for (const auto& s : shaw.special_points)
    if (s.kind == "unit_multiplier") loss = loss ? loss : &s;
  double omega_star = NAN, e_loss = INFINITY;
  {
    double lo = 0.5, hi = 0.62;
    for (int k = 0; k < 60 && hi - lo > 1e-12; ++k) {
      const double m = 0.5 * (lo + hi);
      (half_map_slope(m, 0.1, 0.3, 0.6) > -1.0 ? lo : hi) = m;
    }
    omega_star = 0.5 * (lo + hi);
  }
  if (loss) e_loss = std::abs(loss->param - omega_star);
  res.check_at_most("frf_shaw_loss_of_stability", e_loss, loss ? 0.5 * loss->bracket + 1e-9 : 0.0,
                    Kind::quantitative,
                    "a real multiplier through +1 against the closed-form map's g'(Z) = -1 at "
                    "Omega " +
                        fmt(omega_star, 10) + " (half the bracket + the map's own 1e-9)");
  res.check_true("frf_shaw_stable_then_unstable",
                 !shaw.points.empty() && shaw.points.front().stable && !shaw.points.back().stable,
                 Kind::quantitative, "stable at Omega 0.5, unstable at the branch's last point");
  res.extra()["shaw"] = branch_summary(shaw);

  res.claim({"The rotating force's frequency response is the circle A(Omega)",
             "docs/physics.md: the exact circle, radius A(Omega) and lag delta(Omega)",
             "continuation over Omega 0.1 ... 3 meets A to " + fmt(e_r, 2) + ", delta to " +
                 fmt(e_lag, 2) + " and the closed-form multipliers to " + fmt(e_mu, 2),
             "Each point is the periodic orbit on the branch; the closed forms share no code "
             "with it.",
             {"frf_circle_branch_complete", "frf_circle_radius", "frf_circle_lag",
              "frf_circle_multipliers", "frf_circle_dissipation", "frf_circle_energy_balance",
              "frf_circle_stability"}});
  res.claim({"Den Hartog's amplitude where his solution exists, stops where it does not",
             "Den Hartog (1931): the non-stop amplitude X0 and his existence boundary",
             "amplitude to " + fmt(e_amp, 2) + " over " + n1 + "; two stops below Omega " +
                 (change ? fmt(change->param, 10) : "?") +
                 " and none above, where the boundary is mu/beta = 0.4 (" + fmt(crossing, 10) + ")",
             "The stop-count change is refined by bisection with the orbit solver on each side.",
             {"frf_denhartog_branch_complete", "frf_denhartog_amplitude", "frf_denhartog_lag",
              "frf_denhartog_regime_mismatches", "frf_denhartog_stop_change_bracket",
              "frf_denhartog_stop_change_vs_boundary", "frf_denhartog_special_points"}});

  // ---- the figure --------------------------------------------------------------------------
  const int bc = branch_block(d, "circle (Fig. 5 left)", circle, true);
  const int bd = branch_block(d, "Den Hartog 1-D", dh, false);
  const int bs = branch_block(d, "Shaw 1-D", shaw, false);
  const int sd = special_block(d, "Den Hartog special points", dh, false);
  const int ss = special_block(d, "Shaw special points", shaw, false);
  const int rc = d.block("closed forms", "Omega circle_A den_hartog_X0(or NaN)");
  for (int k = 0; k <= 290; ++k) {
    const double Om = 0.1 + 0.01 * k;
    const auto c = reference::rotating_circle(beta, Om, xi, mu, f5.system.mu_s);
    const auto r = reference::den_hartog(params(Om, xi1, mu1, mu1));
    d.row({Om, c.radius, r.exists ? r.amplitude : NAN});
  }
  d.write();
  std::ostringstream gp;
  const std::string f = "'frf.dat'";
  gp << "set multiplot layout 1,3 title 'Frequency responses by continuation (exact law): "
        "solid stable, dashed unstable'\nset grid\nset key top right font ',8'\n"
     << "set xlabel '{/Symbol W}'\n"
     << "set title 'rotating force (Fig. 5 left): radius'\nset ylabel 'max |q|'\nplot " << f
     << " index " << rc << " u 1:2 w l lw 4 lc rgb '#cccccc' t 'closed form A', '' index " << bc
     << " u 1:2 w lp pt 7 ps 0.5 lc rgb '#1f78b4' t 'stable', '' index " << bc
     << " u 1:3 w lp pt 6 ps 0.5 dt 2 lc rgb '#e31a1c' t 'unstable'\n"
     << "set title '1-D, {/Symbol x} 0.5, {/Symbol m}/{/Symbol b} 0.4'\nset ylabel 'max |x|'\n"
     << "plot " << f << " index " << rc
     << " u 1:3 w l lw 4 lc rgb '#cccccc' t 'Den Hartog X_0', '' index " << bd
     << " u 1:2 w lp pt 7 ps 0.5 lc rgb '#1f78b4' t 'stable', '' index " << bd
     << " u 1:3 w lp pt 6 ps 0.5 dt 2 lc rgb '#e31a1c' t 'unstable', '' index " << sd
     << " u 1:2 w p pt 4 ps 2 lc rgb 'black' t 'stop-count change'\n"
     << "set title 'Shaw 1-D, {/Symbol x} 0.1, {/Symbol m}_k 0.3, {/Symbol m}_s 0.6'\n"
     << "plot " << f << " index " << bs
     << " u 1:2 w lp pt 7 ps 0.5 lc rgb '#1f78b4' t 'stable', '' index " << bs
     << " u 1:3 w lp pt 6 ps 0.5 dt 2 lc rgb '#e31a1c' t 'unstable', '' index " << ss
     << " u 1:2 w p pt 4 ps 2 lc rgb 'black' t 'multiplier +1'\nunset multiplot\n";
  render(res, "frf", gp.str(), 1500, 480,
         "Frequency responses followed by pseudo-arclength continuation. Left: the rotating "
         "force of Fig. 5 (left), the circle's radius against Omega with its closed form. "
         "Middle: the 1-D oscillator (xi 0.5, mu/beta 0.4): two stops per period below the "
         "marked stop-count change, Den Hartog's non-stop amplitude above. Right: Shaw's "
         "symmetric two-stop orbit, unstable (dashed) beyond the marked multiplier crossing.");
  return res.finish();
}

} // namespace coulomb2d::repro
