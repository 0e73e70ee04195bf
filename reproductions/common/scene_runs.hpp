#pragma once
// One scene run with every model the reproductions compare: the exact law, Xia's model at the
// chosen alpha (per-component weight), its isotropic variant, and Xia's model in the literal
// reading of the stick resultant; the stop counts in all readings; the standard panel figure.
#include "motion_law.hpp"
#include "repro.hpp"

namespace coulomb2d::repro {

/// Stops in the last period, counted by their beginning time strictly inside the window (a stop
/// that straddles the window start began in the previous period and recurs at its end).
struct StopCounts {
  double whole = 0, x = 0, y = 0;    ///< whole mass, |x'| alone, |y'| alone
  double x_cycles = 0, y_cycles = 0; ///< forcing cycles of each axis in the period
  double per_x_cycle = 0,
         per_y_cycle = 0; ///< the paper's apparent count (docs/physics.md §errata 11)
  double x_per_x_cycle = 0, y_per_y_cycle = 0; ///< component stops per own forcing cycle
};
StopCounts stop_counts(const Run&);
json stop_json(const StopCounts&);

struct SceneRuns {
  std::string name, file;
  double alpha = 0;
  Run exact, xia, iso, literal;
};

/// Runs the scene file with all four models (Xia at `alpha`; the literal reading with rk4,
/// dt = 1e-3, because with mu_s = mu_k it is the discontinuous sign law that dopri5 cannot step
/// across) and records them as scenes of the results.
SceneRuns run_all(Results&, const std::string& name, const std::string& file, double alpha);

/// The paper's panel layout for one scene (2 x 4): x(t), y(t), phase diagrams (x, x') and
/// (y, y'), orbit y against x, friction locus F_mu_y against F_mu_x with the limit circle mu_s,
/// friction direction angle theta(t), |F_mu|(t); exact solid, Xia dashed, isotropic dotted.
void scene_panels(Results&, const SceneRuns&, const std::string& stem, const std::string& title,
                  const std::string& caption);

/// The smallest corner of the orbit at its stick points (stick intervals with recorded motion on
/// both sides): the angle between the direction of arrival (the velocity of the last recorded
/// state before the stop whose speed is at least `frac` of the recorded peak) and of departure
/// (the first such state after the breakaway), folded into [0, pi/2]. A smooth closed curve (a
/// conic) has none. NaN when there is no such stick interval.
double orbit_corner(const Run&, double frac);

/// What the reading choices change for this scene (orbit, stops, stick fraction, amplitudes).
json reading_comparison(const SceneRuns&);

/// The invariants of every run: energy balance per recorded period (all models; 1e-9
/// for the exact one), and the exact friction law (|F_mu| <= mu_s, = mu_k sliding, no stick
/// while |F_in| > mu_s). Called by check_runs_finished.
void check_invariants(Results&, const std::string& prefix, const SceneRuns&);
/// The exact friction law read from the motion of an exact run (motion_law.hpp), recorded as
/// checks named <prefix>_friction_law_sliding, _at_rest_in_sticks, _sticks_within_mu_s,
/// _breakaway_at_mu_s, _stop_within_mu_s.
MotionLaw check_motion_law(Results&, const std::string& prefix, const Run&);
/// Standard checks every figure makes on its runs: all runs finished, steady, the invariants.
void check_runs_finished(Results&, const std::string& prefix, const SceneRuns&);

} // namespace coulomb2d::repro
