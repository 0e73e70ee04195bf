// Fig. 3: the friction force (unit normal force) against the velocity for several alpha,
// Eqs. (24)-(26), and how close the curve comes to the set-valued Coulomb law as alpha grows.
//
// On one axis (v = (v, 0), F_in = (c, 0)) Xia's acting friction F_mu = F_in - F_r is
//   literal reading (Eqs. 21-22 with 17):  F_mu = sgn(v) [mu_s w + mu_k (1 - w)],   w = sech(alpha
//   v) consistent reading (docs/physics.md §errata 5):   F_mu = clamp(c, mu_s) w + mu_k sgn(v) (1 -
//   w).
// The set-valued law is the graph G = {(0, f): |f| <= mu_s} u {(v, mu_k sgn v): v != 0}. A curve
// point (v, F) with v > 0 lies at the distance min(v, |F - mu_k|) = min(v, m w) from G, with
// m = mu_s - mu_k (literal) or |c - mu_k| (consistent), and m = |c + mu_k| for v < 0. Since v
// grows and m sech(alpha v) falls, the largest distance is the root of v = m sech(alpha v): the
// closed form the measured distance is checked against. It falls like ln(alpha)/alpha.
#include <algorithm>
#include <cmath>
#include <sstream>

#include "coulomb2d/xia_model.hpp"
#include "figures.hpp"

namespace coulomb2d::repro {

namespace {

struct Curve {
  std::string name;
  StickResultant reading;
  double c; // the input force F_in (x component)
};

double friction(const Curve& k, double mu_s, double mu_k, double alpha, double v) {
  const XiaParameters p{System{.xi_x = 0.0, .xi_y = 0.0, .mu_k = mu_k, .mu_s = mu_s}, alpha, false,
                        k.reading};
  // xi = 0 and q = 0: F_in = forcing = c.
  return xia_forces(p, {k.c, 0.0}, {0.0, 0.0}, {v, 0.0}).friction.x;
}

// The root of v = m sech(alpha v) (bisection to round-off): the largest distance from G.
double predicted_distance(double m, double alpha) {
  if (m <= 0) return 0.0;
  double a = 0.0, b = m;
  for (int i = 0; i < 200; ++i) {
    const double c = 0.5 * (a + b);
    (c < m * sech(alpha * c) ? a : b) = c;
  }
  return 0.5 * (a + b);
}

// The largest distance from G over v on a log grid in [1e-9, 2] on both sides.
double measured_distance(const Curve& k, double mu_s, double mu_k, double alpha) {
  double d = 0.0;
  constexpr int n = 40000;
  for (int i = 0; i <= n; ++i) {
    const double v = 1e-9 * std::pow(2e9, static_cast<double>(i) / n);
    for (double sv : {v, -v}) {
      const double F = friction(k, mu_s, mu_k, alpha, sv);
      const double to_line = std::abs(F - mu_k * (sv > 0 ? 1.0 : -1.0));
      const double to_segment =
          std::abs(F) <= mu_s ? std::abs(sv) : std::hypot(sv, std::abs(F) - mu_s);
      d = std::max(d, std::min(to_line, to_segment));
    }
  }
  return d;
}

} // namespace

int reproduce_fig3(const ReproOptions& options) {
  Results res("fig3", "Friction force against velocity for several alpha (Eqs. 24-26)",
              "Fig. 3. The friction force with unit normal force as a function of the velocity for "
              "different parameter values alpha.",
              "Xia's hyperbolic-secant weight turns the set-valued Coulomb law into a continuous "
              "curve; as alpha grows the curve approaches the set-valued graph. We draw the curve "
              "in both readings of the stick resultant and measure its distance from the "
              "set-valued law against alpha, checked against the closed form of that distance.",
              options);
  const double mu_s = 0.4, mu_k = 0.3;
  res.assumption("mu_s, mu_k", {{"mu_s", mu_s}, {"mu_k", mu_k}},
                 "The caption gives no coefficients; mu_s > mu_k (Fig. 8's values) makes the "
                 "static peak of the weight visible, which mu_s = mu_k would hide.",
                 "The distance from the set-valued law scales with m = mu_s - mu_k (literal) or "
                 "|F_in -/+ mu_k| (consistent): only the prefactor changes, not the rate.");
  res.assumption("alpha values", json::array({1, 10, 100, 1000, 10000}),
                 "A decade apart from a visibly smooth curve (1) to a nearly set-valued one "
                 "(1e4); the paper does not state its alphas.",
                 "The distance is computed for each; its closed form holds for every alpha.");
  res.assumption("input force F_in on the stuck side", json::array({0.0, 0.2}),
                 "The consistent reading's curve depends on the input force at v = 0: F_in = 0 "
                 "gives the regularised sign, F_in = 0.2 (< mu_s) a stuck-side value.",
                 "Any |F_in| <= mu_s gives the same rate; m = max(|F_in - mu_k|, |F_in + mu_k|).");

  const std::vector<Curve> curves{{"literal", StickResultant::literal, 0.0},
                                  {"consistent_Fin_0", StickResultant::consistent, 0.0},
                                  {"consistent_Fin_0.2", StickResultant::consistent, 0.2}};
  const std::vector<double> alphas{1, 10, 100, 1000, 10000};

  // Data: the curves on a linear grid of v in [-0.5, 0.5] (plus a fine grid near 0).
  DataFile d(res.out() / "fig3.dat");
  std::vector<double> vs;
  for (int i = -1000; i <= 1000; ++i) vs.push_back(0.5 * i / 1000.0);
  for (int i = 1; i <= 400; ++i) {
    const double v = 1e-5 * std::pow(1e4, i / 400.0) * 0.05;
    vs.push_back(v);
    vs.push_back(-v);
  }
  std::sort(vs.begin(), vs.end());
  vs.erase(std::unique(vs.begin(), vs.end()), vs.end());
  std::vector<int> idx;
  for (const Curve& k : curves) {
    std::string cols = "v";
    for (double a : alphas) cols += " F(alpha=" + fmt(a) + ")";
    idx.push_back(d.block(k.name, cols));
    for (double v : vs) {
      std::vector<double> row{v};
      for (double a : alphas) row.push_back(v == 0.0 ? NAN : friction(k, mu_s, mu_k, a, v));
      d.row(row);
    }
  }
  // Distances against alpha.
  const int idist = d.block("distance from the set-valued law",
                            "alpha measured(literal) predicted(literal) measured(Fin0) "
                            "predicted(Fin0) measured(Fin0.2) predicted(Fin0.2)");
  const std::vector<double> dalphas{1, 10, 100, 1e3, 1e4, 1e5, 1e6};
  json table = json::array();
  std::vector<std::vector<double>> measured(curves.size());
  for (double a : dalphas) {
    std::vector<double> row{a};
    json jr = {{"alpha", a}};
    for (std::size_t c = 0; c < curves.size(); ++c) {
      const Curve& k = curves[c];
      const double m = k.reading == StickResultant::literal
                           ? mu_s - mu_k
                           : std::max(std::abs(k.c - mu_k), std::abs(k.c + mu_k));
      const double meas = measured_distance(k, mu_s, mu_k, a), pred = predicted_distance(m, a);
      measured[c].push_back(meas);
      row.push_back(meas);
      row.push_back(pred);
      jr[k.name] = {{"measured", meas}, {"predicted", pred}};
      // The maximum is sampled on a log grid of ratio (2e9)^(1/40000) = 1 + 5.4e-4 per point:
      // the nearest point misses the true maximiser by up to 2.7e-4 relative in v, and the
      // distance min(v, m w) there is off by about as much (measured up to 4.5e-4): 2e-3.
      res.check("fig3_distance_" + k.name + "_alpha_" + fmt(a), rel_err(meas, pred), 0.0, 2e-3,
                Kind::quantitative,
                "relative difference of the measured largest distance from the set-valued law "
                "(log grid, 40001 points per side) and the root of v = m sech(alpha v); "
                "measured " +
                    fmt(meas, 8) + ", predicted " + fmt(pred, 8));
    }
    d.row(row);
    table.push_back(jr);
  }
  d.write();
  json orders = json::object();
  for (std::size_t c = 0; c < curves.size(); ++c) {
    bool decreasing = true;
    for (std::size_t i = 1; i < measured[c].size(); ++i)
      decreasing = decreasing && measured[c][i] < measured[c][i - 1];
    res.check_true("fig3_distance_decreases_" + curves[c].name, decreasing, Kind::claim,
                   "the curve tends to the set-valued law: the distance falls strictly for alpha = "
                   "1 ... 1e6");
    std::vector<double> pred;
    for (const auto& r : table) pred.push_back(r[curves[c].name]["predicted"].get<double>());
    const double p = fit_order(dalphas, measured[c]), pp = fit_order(dalphas, pred);
    orders[curves[c].name] = {{"measured", p}, {"closed_form", pp}};
    // Each measured distance is the closed form times (1 + d_i), |d_i| <= 2e-3 (the check
    // above); the least-squares slope over x_i = ln(alpha_i) then moves by at most
    // 2e-3 sum|x_i - x_mean| / sum (x_i - x_mean)^2 = 2e-3 * 0.186 for alpha = 1 ... 1e6 (one
    // point per decade): 4e-4 (measured 1e-5 ... 2.5e-5).
    res.check("fig3_distance_rate_" + curves[c].name, p, pp, 4e-4, Kind::quantitative,
              "least-squares slope of log(distance) against log(alpha), measured against the "
              "slope of the closed form (ln(alpha)/alpha-like: between -1 and 0)");
    res.check_true("fig3_distance_rate_sublinear_" + curves[c].name, p > -1.0 && p < 0.0,
                   Kind::quantitative,
                   "the slope " + fmt(p, 4) + " lies in (-1, 0): slower than 1/alpha by the log");
  }
  res.convergence()["distance_vs_alpha"] = table;
  std::vector<std::string> evidence;
  for (const auto& k : curves) {
    evidence.push_back("fig3_distance_decreases_" + k.name);
    evidence.push_back("fig3_distance_rate_" + k.name);
    for (double a : dalphas) evidence.push_back("fig3_distance_" + k.name + "_alpha_" + fmt(a));
  }
  res.claim({"The friction curve approaches the Coulomb law as alpha grows",
             "Fig. 3: curves for several alpha tending to the set-valued law",
             "the largest distance of the curve from the set-valued graph falls strictly from "
             "alpha 1 to 1e6 in both readings, matches its closed form (the root of v = m "
             "sech(alpha v)) at every alpha, and falls like ln(alpha)/alpha (fitted slopes " +
                 fmt(orders["literal"]["measured"].get<double>(), 3) + ", " +
                 fmt(orders["consistent_Fin_0"]["measured"].get<double>(), 3) + ", " +
                 fmt(orders["consistent_Fin_0.2"]["measured"].get<double>(), 3) + ")",
             "A statement about the friction law of one velocity component; whether the motion "
             "converges is another question (alpha_convergence).",
             evidence});
  res.convergence()["orders"] = orders;

  std::ostringstream gp;
  const std::string f = "'fig3.dat'";
  gp << "set multiplot layout 1,3 title 'Fig. 3: friction force (N = 1) against velocity, "
        "mu_s = 0.4, mu_k = 0.3'\n"
     << "set grid\nset xlabel 'velocity v'\nset ylabel 'F_{/Symbol m}'\nset xrange [-0.5:0.5]\n"
     << "set yrange [-0.5:0.5]\nset key bottom right font ',8'\n";
  auto panel = [&](int i, const std::string& title) {
    gp << "set title '" << title << "'\nplot ";
    for (std::size_t a = 0; a < alphas.size(); ++a)
      gp << (a ? ", " : "") << f << " index " << i << " u 1:" << a + 2
         << " w l lw 1.5 t '{/Symbol a} = " << fmt(alphas[a]) << "'";
    gp << ", '-' w l lw 2 lc rgb 'black' dt 2 t 'Coulomb (set-valued)'\n"
       << "-0.5 " << -mu_k << "\n0 " << -mu_k << "\n0 " << mu_s << "\n0 " << -mu_s << "\n\n0 "
       << mu_k << "\n0.5 " << mu_k << "\ne\n";
  };
  panel(idx[0], "literal reading: mu_s w + mu_k (1-w)");
  panel(idx[1], "consistent reading, F_{in} = 0");
  gp << "set title 'distance from the set-valued law'\nset logscale xy\nset xrange [*:*]\n"
     << "set yrange [*:*]\nset xlabel '{/Symbol a}'\nset ylabel 'largest distance'\n"
     << "set format x '10^{%L}'\nset format y '10^{%L}'\nset key top right\n"
     << "plot " << f << " index " << idist << " u 1:2 w p pt 7 t 'literal', '' index " << idist
     << " u 1:3 w l t 'closed form', '' index " << idist
     << " u 1:4 w p pt 5 t 'F_{in}=0', '' index " << idist
     << " u 1:5 w l t 'closed form', '' index " << idist
     << " u 1:6 w p pt 9 t 'F_{in}=0.2', '' index " << idist << " u 1:7 w l t 'closed form'\n";
  render(res, "fig3", gp.str(), 1500, 500,
         "Fig. 3: friction force against velocity for alpha = 1 ... 1e4 in the literal and the "
         "consistent reading (F_in = 0), with the set-valued Coulomb law dashed; right: the "
         "largest distance of the curve from the set-valued law against alpha, measured and in "
         "closed form.");
  res.readings()["stick_resultant"] =
      "literal: F_mu = sgn(v)[mu_s w + mu_k (1 - w)], a static peak mu_s at v -> 0 for any F_in "
      "(the drawn 'friction characteristic'); consistent: F_mu = clamp(F_in) w + mu_k sgn(v)(1 - "
      "w), which at v -> 0 equals the input force, not mu_s. Both approach the set-valued law at "
      "the rate ln(alpha)/alpha.";
  return res.finish();
}

} // namespace coulomb2d::repro
