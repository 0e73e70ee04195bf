#pragma once
// Xia's models against the exact law as alpha grows, with the integrator's share taken out: at
// each alpha the model is solved on a ladder of integrator tolerances (and, where both are
// feasible, by dopri5 and by rosenbrock4) until the answer stops changing, and only an
// integrator-converged answer counts as the model's error. A smooth model's answer at large alpha
// depends on the integrator (dopri5 steps jump over the brief near-zero-velocity window and give
// errors that look too good), so an unconverged point is reported as such, never fitted.
#include <string>
#include <vector>

#include "repro.hpp"

namespace coulomb2d::repro {

/// One integrator setting of a ladder.
struct Rung {
  Method method;
  double rtol;
};

/// The integrator ladder for one alpha, tried in order per method until the answer stops
/// changing: dopri5 at rtol 1e-8, 1e-10 (1e-12) up to alpha 1e4; from alpha 1e4 on rosenbrock4 at
/// 1e-8, 1e-9, 1e-10 (1e-11), the stiff method whose steps cannot jump over the sech layer (width
/// ~1/alpha in speed); from 1e5 on rosenbrock4 alone (dopri5 needs ~alpha mu_k steps per unit
/// time there, or jumps the layer). The rungs in brackets only with `full`.
std::vector<Rung> default_ladder(double alpha, bool full);

struct AlphaPoint {
  double alpha = 0.0;
  Model model = Model::xia;
  json runs = json::array(); ///< every rung: method, rtol, status, steady, answer, seconds
  bool finished = false;     ///< the accepted rungs finished and are steady
  bool converged = false;    ///< the answer stopped changing (integrator-converged)
  /// The error is at least 1e-8 of the orbit's size: above what the ladder can attribute to the
  /// model (its convergence allowance is 1e-9 of the size). An unresolved error is not fitted.
  bool resolved = false;
  std::string verdict; ///< why (not) converged, in words
  std::string method;  ///< the rung whose answer is reported
  double rtol = 0.0;
  double max_abs_x = 0.0, max_abs_y = 0.0, stick_fraction = 0.0, stops = 0.0;
  double err = 0.0;       ///< max(|max|x| - exact|, |max|y| - exact|)
  double err_stick = 0.0; ///< |stick fraction - exact|
  double err_stops = 0.0; ///< |stops per period - exact|
  double spread = 0.0;    ///< largest change of the answer between the accepted rungs
  double seconds = 0.0;
  json to_json() const;
};

/// The integrator-converged answer of `model` at `alpha` on `base`, against the exact run.
/// `periods` overrides the scene's run length (the steady orbit needs only the transient to
/// decay; every rung must be steady). Per method the rungs are run in order; the method has
/// converged when two successive rungs, both finished and steady, agree to within
/// max(0.1 err, 1e-9 scale) in max|x| and max|y| (scale: the exact orbit's extent): the error is
/// then known to 10 %. Further rungs of that method are skipped. Where two methods converged,
/// they must agree to that too.
/// `periods` <= 0 keeps the scene's own run length; `need_steady` = false for forcing without a
/// period (a time series), where "steady" has no meaning: then finished suffices.
AlphaPoint converged_point(const Scene& base, const Run& exact, Model model, double alpha,
                           const std::vector<Rung>& ladder, double periods,
                           bool need_steady = true);

/// Least-squares slope of log(err) against log(alpha) with its standard error (NaN when fewer
/// than 3 points): err ~ C alpha^slope.
struct RateFit {
  double slope = 0.0, stderr_slope = 0.0, intercept = 0.0;
  int points = 0;
};
RateFit fit_rate(const std::vector<double>& alpha, const std::vector<double>& err);

} // namespace coulomb2d::repro
