#pragma once
// Shared pieces of the exact isotropic Coulomb model (docs/physics.md, "The exact
// isotropic Coulomb law"): the input force (Eq. 23), the stop decision (stick or instant reversal),
// the breakaway search, and the bookkeeping of samples, events, stick intervals and chattering that
// the event-driven 2-D solver, the analytic 1-D solver and Moreau-Jean share.
// Light on purpose: the root finders and integrators stay in the solvers' .cpp files.
#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <vector>

#include "coulomb2d/input_force.hpp"
#include "coulomb2d/scene.hpp"
#include "coulomb2d/solution.hpp"
#include "coulomb2d/solve.hpp"

namespace coulomb2d::exact {

using coulomb2d::input_force; // Eq. (23), input_force.hpp

/// The root of f in [a, b] from a bracket f(a) f(b) <= 0 by TOMS 748, to 1e-14 + 4 ulp in time:
/// the end of the final bracket on the side of b (the root is reached, never left behind).
double bracketed_root(const std::function<double(double)>& f, double a, double b, double fa,
                      double fb);

/// The frequency that sets sampling steps (the output grid, Xia's largest step): the largest
/// Omega of a forced harmonic term and, for a time series, pi (n - 1)/(t_n - t_0), the Nyquist
/// frequency of its mean spacing (of its smallest one for a uniform series). Not the smallest
/// spacing (AxisForcing::max_frequency): one interval of 1e-9 in a CSV series set the output step
/// of the whole run to a fraction of it (duration 1e-3: 145 s, 2.9 GB).
double sampling_frequency(const Forcing&);

/// The spacing of the output grid: 1/64 of the shortest of the periods 2 pi/sampling_frequency
/// and of the natural period 2 pi. It keeps the quintic Hermite dense output (trajectory.hpp) at
/// ~1e-11 for harmonic forcing. A run of duration D has at most 64 D max(1, w)/(2 pi) grid
/// times, w = sampling_frequency: for a series at most 32 (n - 1) D/(t_n - t_0) <= 32 n.
double output_step(const Scene&);

/// The decision at a stop (v = 0) with input force F_in whose rate (at the fixed position) is
/// dF_in: an instant reversal when |F_in| > mu_s, or when |F_in| equals mu_s to round-off
/// (relative 64 eps) and is increasing; otherwise the mass sticks.
bool stop_is_reversal(Vec2 F_in, Vec2 dF_in, double mu_s);

/// The first strict upward zero crossing of g in (t0, t1]: g is sampled with a spacing of at most
/// h, a local maximum between two samples (a + to - sign change of dg) is located and checked so
/// that a short excursion above zero is not missed, and the crossing is refined with TOMS 748 to
/// 1e-14 + 4 ulp in time. A start value g(t0) >= 0 is never a crossing (strict sign change), so
/// an event just handled at t0 is not found again; g must exceed `margin` (not merely 0) for a
/// crossing, so that a touch at round-off is not one. `calls` counts evaluations of g and dg.
/// With after_touch, t0 is a touch the caller has handled (g(t0) = 0 to round-off at a maximum: a
/// slide from it had zero length), and a crossing counts only once g has fallen below -margin
/// after t0 (at a sample, or at a local minimum located between two samples); without it, the
/// local maximum at t0 itself would be found again as a crossing just after t0.
std::optional<double> find_upcrossing(const std::function<double(double)>& g,
                                      const std::function<double(double)>& dg, double t0, double t1,
                                      double h, std::int64_t& calls, double margin,
                                      bool after_touch = false);

/// The breakaway time of a mass stuck at q_s from t0: the first upward crossing of
/// |F(t) - q_s|^2 - mu_s^2 in (t0, t1] (find_upcrossing with spacing h); nullopt when it stays
/// stuck (also decided at once when |q_s| + |F|_max < mu_s, a bound that holds for all t).
/// With a time series the search runs piece by piece between its sample times (where F is
/// linear, or a cubic, in closed form: no finer sampling is needed there than the harmonic part's
/// h; a cubic piece is sampled at least 8 times), not at the series' smallest spacing.
/// after_touch as for find_upcrossing: |F(t0) - q_s| = mu_s to round-off, and a slide from t0 had
/// zero length.
std::optional<double> find_breakaway(const Forcing& forcing, Vec2 q_s, double mu_s, double t0,
                                     double t1, double h, std::int64_t& calls,
                                     bool after_touch = false);

/// The breakaway search of a mass stuck at z_s d on the line d of a collinear scene, whose forcing
/// is F(t) = d G(t) (collinear_direction): the time find_breakaway(forcing, z_s d, ...) finds.
/// When G is one harmonic, G(t) = beta cos(Omega t + phi) with Omega > 0 (the terms of both axes
/// with equal Omega combined), it is in closed form: the first t > t0 with G(t) = z_s + mu_s
/// rising or G(t) = z_s - mu_s falling (acos), polished by a Newton step on G to ~1e-15. Any other
/// forcing (several frequencies, a constant term, a time series), and the cases where the closed
/// form cannot decide as the sampled search does (a crossing tangent to the level, or within
/// 1e-9 of t0 or t1), take find_breakaway. The forcing must outlive this object. (Used by the
/// 1-D solver and defined with it, exact_analytic_1d.cpp.)
class LineBreakaway {
public:
  LineBreakaway(const Forcing& forcing, Vec2 d);
  /// True when G is one harmonic: the closed form is tried first.
  bool harmonic() const { return Omega_ > 0.0; }
  struct Result {
    std::optional<double> t;  ///< the breakaway time; nullopt when it stays stuck up to t1
    bool closed_form = false; ///< false: find_breakaway decided
  };
  /// The first breakaway in (t0, t1]; h, calls and after_touch as for find_breakaway (a touch
  /// at t0 is a level crossed within 1e-9 of t0 or tangent to it: find_breakaway decides).
  Result operator()(double z_s, double mu_s, double t0, double t1, double h, std::int64_t& calls,
                    bool after_touch = false) const;

private:
  const Forcing* forcing_;
  Vec2 d_;
  double beta_ = 0.0, Omega_ = 0.0, phi_ = 0.0; // G(t) = beta cos(Omega t + phi), beta > 0
};

/// Fills a Solution: samples (from SolveOptions::record_from on; all of them to
/// SolveOptions::sink when set), events with the two samples before and after, stick intervals
/// (stored from record_from on, or all with SolveOptions::keep_events; all counted), and the
/// chatter guard.
class Recorder {
public:
  /// Events more than `chatter_events` within `chatter_span` of time: chattering.
  static constexpr int chatter_events = 1000;
  static constexpr double chatter_span = 1e-9;
  /// An absolute bound on the number of events of one run.
  static constexpr std::int64_t event_budget = 50'000'000;

  Recorder(Solution& sol, const SolveOptions& options)
      : sol_(sol), record_from_(options.record_from),
        events_from_(options.keep_events ? -std::numeric_limits<double>::infinity()
                                         : options.record_from),
        sink_(options.sink ? &options.sink : nullptr) {}

  /// The sample of a sliding state: friction mu_k e with e = v/|v| (or F_in/|F_in| at v = 0).
  static Sample slip_sample(const Scene&, double t, const State& s, Vec2 direction);
  /// The sample of a stuck state: v = 0, accel = 0, friction = F_in.
  static Sample stick_sample(const Scene&, double t, Vec2 q);

  void sample(const Sample& s);
  /// True when a sample at t would be kept (t >= record_from) or streamed (a sink is set):
  /// solvers build a sample only then, so that the part of a run before record_from costs no
  /// output work. Never used to decide how to compute (recording does not change the steps).
  bool records(double t) const { return sink_ || t >= record_from_; }
  /// Records an event and its before/after samples. Returns false when the chatter guard or the
  /// event budget fired: the solution's status is then set.
  bool event(EventKind kind, const Sample& before, const Sample& after);
  /// An event without its two samples (time-stepping: the switch lies inside a step): counted,
  /// stored from record_from on (or always, keep_events).
  bool mark(EventKind kind, double t, Vec2 q);
  /// A stick interval of positive length: counted, stored when it ends at or after record_from
  /// (or always, keep_events).
  void stick(double begin, double end, Vec2 q);
  void fail(Status status, std::string message);

private:
  Solution& sol_;
  double record_from_;
  double events_from_; // record_from, or -infinity with keep_events
  const SampleSink* sink_;
  double sink_t_ = -std::numeric_limits<double>::infinity(); // the last streamed time
  std::vector<double> ring_;                                 // the last chatter_events event times
  std::size_t next_ = 0;
};

/// The direction of friction for a mass at rest: F_in/|F_in| (zero vector when F_in = 0).
inline Vec2 unit_or_zero(Vec2 a) {
  const double n = norm(a);
  return n > 0.0 ? a / n : Vec2{};
}

/// A stop extrapolated from a slide state close to it: the speed s = |v| falls at
/// rate = mu_k - F_in.e (e = v/|v|; docs/physics.md, exact law), so to first order the stop is
/// tau = s/rate later, at q + (s tau/2) e. With harmonic forcing (|F''| bounded) also to second
/// order, with the rate's time derivative r1 exact from the state:
///   s = rate tau + r1 tau^2/2,  tau ~ s/rate - r1 (s/rate)^2/(2 rate),
/// and the better of the two is returned. `error` estimates the larger of the time error and the
/// distance to the true stop from the neglected terms: the turning of e towards the line of F_in
/// (|F_in| sin^2 of the angle), the rate's next derivative, and the iterate. Checked against an
/// independent integration of the approach (tests/exact/turning_stop_test.cpp).
struct StopExtrapolation {
  double tau = 0.0;     ///< the time to the stop
  Vec2 q_stop{};        ///< the stop position
  double error = 0.0;   ///< estimated bound of |t* error| and |q* error|: max(error_t, error_q)
  double error_t = 0.0; ///< ... of |t* error|
  double error_q = 0.0; ///< ... of |q* error|
  double rate = 0.0;    ///< mu_k - F_in.e > 0
  double excess = 0.0;  ///< |F_in| - mu_k at the state (< 0 where a turning stop can end)
  double drift = 0.0;   ///< the bound of |d|F_in|/dt| (and of d rate/dt besides the turning) used
  int order = 1;        ///< 1 or 2
};
/// nullopt when v = 0 or the speed is not falling (rate <= 0).
std::optional<StopExtrapolation> extrapolate_stop(const Scene&, double t, const State& x);
/// The same with forcing_curvature_bound(scene.forcing) given: it depends on the scene only,
/// so a solver that extrapolates at every step computes it once.
std::optional<StopExtrapolation> extrapolate_stop(const Scene&, double t, const State& x,
                                                  double curvature_bound);
/// A bound of |F''(t)| for harmonic forcing: per axis its amplitude bound times its largest
/// Omega squared (>= sum |beta| Omega^2).
double forcing_curvature_bound(const Forcing&);

/// Diagnostics of the 2-D event solver: the approach phases in the variable sigma (see
/// exact_event.cpp) and their accepted steps, the stops (located or extrapolated), the Radau
/// steps of stiff slides and those of the approach tails in t.
struct EventDiagnostics {
  std::int64_t approaches = 0;
  std::int64_t approach_steps = 0;          ///< explicit (rkf78) steps in sigma
  std::int64_t implicit_approach_steps = 0; ///< Radau IIA steps in sigma (a stiff approach)
  std::int64_t stops = 0;
  std::int64_t stiff_steps = 0; ///< Radau IIA steps (stiff slides: radau5.hpp)
  std::int64_t tail_steps = 0;  ///< Radau IIA steps of the approach to a turning stop, in t
};
/// solve_exact_event with its diagnostics.
Solution solve_exact_event(const Scene&, const SolveOptions&, EventDiagnostics&);

} // namespace coulomb2d::exact
