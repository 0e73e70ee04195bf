#pragma once
// The exact solver's run of a figure against the independent reference of tests/independent
// (coulomb2d::independent::integrate: a second implementation of the exact law that shares no
// solver code: GSL's bsimp in the Sundman time, its own stops, sticks and breakaways). This is
// the evidence behind the stop-count claims of Figs. 6-8 that does not come from the solver that
// produced the counts.
//
// Compared over the exact run's recorded span [t_begin, t_end] (the last two periods): the
// events (kind and time, paired in order), the stick intervals (begin, end, position), the
// amplitudes max|x|, max|y| of the analysis window (the last period; the solver's through
// analyse(), its dense output) and the final state. The reference also counts its own stick
// intervals beginning in the window: the figures check that count against the paper's.
//
// Tolerance of each quantity (the derivation of tests/independent/compare.hpp, which the unit
// tests apply to the same scenes): 4 (e_ind + e_exact) + 64 eps S, where e_ind is the
// reference's own estimate (its distance to its companion run at rtol/10), e_exact the exact
// solver's (the distance between its run at the scene's rtol and a companion at 10 rtol: an
// estimate of the looser run's error, so an upper estimate of the compared run's), S the
// quantity's scale (max(1, max|x|, max|y|) for positions, t_end for times). The factor 4 is the
// safety factor on an error estimated from one neighbouring tolerance. The amplitudes add the
// dense output's accuracy, which the two exact runs share and so cannot estimate: 2e-12
// (tests/independent/compare.hpp: measured at most 2.4e-13 on Figs. 6-8, 6.1e-12 on 150 random
// scenes; the Hermite interpolant's error h^6 |x^(6)|/720 with h = T/64).
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include "repro.hpp"

namespace coulomb2d::repro {

struct IndependentComparison {
  static constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  bool ran = false;                   ///< the reference and the companion runs finished
  double stops_in_window = nan;       ///< the reference's stick intervals beginning in the window
  std::size_t events = 0, sticks = 0; ///< compared (exact's count in the recorded span)
  std::size_t events_ref = 0, sticks_ref = 0; ///< the reference's count in the same span
  bool kinds_match = false;                   ///< every paired event of the same kind
  double event_time = nan, stick_time = nan, stick_position = nan, amplitude = nan,
         final_state = nan;
  double tol_time = nan, tol_position = nan, tol_amplitude = nan, tol_final = nan;
  double max_abs_x = nan, max_abs_y = nan; ///< the reference's, over the window
};

/// Runs the reference (and the exact solver's companion at 10 rtol) on the exact run's scene and
/// records the checks <prefix>_independent_ran, _event_count, _event_kinds, _event_times,
/// _stick_count, _stick_times, _stick_positions, _amplitudes, _final_state. `exact` must be a
/// run of the exact model (its scene's forcing harmonic).
IndependentComparison check_independent(Results&, const std::string& prefix, const Run& exact);

/// The names of the agreement checks check_independent records (for a claim's list).
std::vector<std::string> independent_check_names(const std::string& prefix);
/// `checks` followed by the agreement checks of `prefix`.
std::vector<std::string> with_independent_checks(const std::string& prefix,
                                                 std::vector<std::string> checks);

} // namespace coulomb2d::repro
