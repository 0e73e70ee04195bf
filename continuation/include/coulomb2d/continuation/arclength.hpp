#pragma once
// Pseudo-arclength continuation of a branch of solutions of G(u, p) = 0, G: R^n x R -> R^n, in
// the parameter p (docs/continuation.md, "The algorithm"). The branch is a curve x(sigma) =
// (u, p)(sigma) parametrised by its arclength; each step
//   predictor  x_pred = x_k + ds t_k            (t_k the unit tangent: [G_u G_p] t_k = 0)
//   corrector  Newton on { G(x) = 0, t_k . (x - x_pred) = 0 }
// so that a fold (dp/dsigma = 0) is passed like any other point. Step-size control: the step
// grows after an easy corrector (<= 3 iterations) and halves after a failed one, down to
// ds_min; below it the problem's own solver at fixed p is tried (the nonsmooth points of an
// orbit branch, where Newton on the period map may fail), else the branch stops there with the
// reason.
//
// Special points between two accepted points, each refined by bisection on the chord between
// them (the midpoint corrected onto the branch on the hyperplane normal to the chord, so that a
// fold inside the bracket is no obstacle) until the parameter is known to `parameter_tolerance`:
//  - label: the problem's integer label changes (an orbit's number of stops per period);
//  - test: one of the problem's test functions changes sign (a multiplier crossing the unit
//    circle: spectral radius - 1);
//  - fold: the tangent's p component changes sign; the fold's p from the Hermite (linear dp/dsigma)
//    interpolation of the final bracket.
// Thread-safe when the problem is: no globals.
#include <any>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace coulomb2d::continuation {

using Vector = std::vector<double>;

/// What evaluate() computes besides G: nothing, G_u alone (the last column of `jacobian` is then
/// ignored: the corrector keeps the G_p of its first iteration, a chord step in p), or [G_u | G_p].
enum class Derivatives { none, state, all };

/// G(u, p) and its Jacobian [G_u | G_p] (n x (n + 1), row major), or why not.
struct Evaluation {
  bool ok = false;
  std::string message;
  Vector residual;
  Vector jacobian;
};

/// What the problem says about a point on the branch: an integer label, test functions, and a
/// payload the problem keeps with the point (e.g. the periodic orbit's description).
struct Observation {
  bool ok = false;
  std::string message;
  int label = 0;
  Vector tests;
  std::any payload;
};

class Problem {
public:
  virtual ~Problem() = default;
  /// n, the number of unknowns u besides the parameter.
  virtual int dimension() const = 0;
  /// G(u, p) and the derivatives asked for.
  virtual Evaluation evaluate(const Vector& u, double p, Derivatives d) = 0;
  /// A corrector iterate is converged when |G| <= this.
  virtual double residual_tolerance(const Vector& u, double p) const = 0;
  /// The label and tests at a converged point.
  virtual Observation observe(const Vector& u, double p) = 0;
  /// A solver at fixed p from a guess (nullopt: none, or it failed; `why` says why).
  virtual std::optional<Vector> solve_at(double p, const Vector& guess, std::string& why) {
    (void)p;
    (void)guess;
    why = "no fixed-parameter solver";
    return std::nullopt;
  }
};

struct Options {
  double from = 0.0, to = 1.0;
  double ds = 0.0;     ///< the first step (<= 0: ds_max / 4)
  double ds_max = 0.0; ///< the largest step along the branch (<= 0: |to - from| / 50)
  double ds_min = 0.0; ///< the smallest (<= 0: ds_max * 1e-6)
  int max_points = 10000;
  int max_corrector_iterations = 8;
  /// The branch stops (with the reason) after this many accepted steps in a row at ds_min: it
  /// does not advance (e.g. where an orbit ceases to exist at a nonsmooth point).
  int max_steps_at_min = 20;
  /// Special points are refined until their parameter is known to this.
  double parameter_tolerance = 1e-8;
  int max_bisections = 80;
  bool refine = true; ///< false: special points are reported with the bracket of the step
};

struct BranchPoint {
  Vector u;
  double p = 0.0;
  Vector tangent;     ///< unit, n + 1 components, the last is dp/dsigma
  double det = 0.0;   ///< det [G_u G_p; t^T]: its sign changes at a branch point, not at a fold
  double sigma = 0.0; ///< arclength from the first point
  int corrector_iterations = 0;
  bool fallback = false; ///< corrected by the problem's solver at fixed p (not by arclength)
  Observation observation;
};

/// branch: det [G_u G_p; t^T] changes sign (a simple branch point, e.g. a symmetry-breaking
/// pitchfork); there the corrector may land on either branch (the point says which it followed:
/// a fold reported at the same parameter means it took the branch that turns back).
enum class SpecialKind { label, test, fold, branch };

struct SpecialPoint {
  SpecialKind kind = SpecialKind::label;
  int test = -1;        ///< kind test: which test function
  double p = 0.0;       ///< the refined parameter
  double bracket = 0.0; ///< the parameter bracket left by the bisection (or the fold estimate's)
  bool resolved = true; ///< false: the bisection stopped early (`message` says why)
  std::string message;
  std::size_t after = 0; ///< between branch points `after` and `after + 1`
  BranchPoint lo, hi;    ///< the bracket's ends on the branch
  int bisections = 0;
};

struct Stats {
  std::int64_t evaluations = 0;       ///< evaluate() calls
  std::int64_t parameter_columns = 0; ///< of which with G_p (Derivatives::all)
  std::int64_t observations = 0, fallbacks = 0;
  int rejected_steps = 0;
};

struct Branch {
  bool complete = false; ///< reached `to`
  std::string message;   ///< why not (where and why the continuation stopped)
  std::vector<BranchPoint> points;
  std::vector<SpecialPoint> special;
  Stats stats;
};

/// Corrects u0 at p = options.from (Newton on G_u, else the problem's solver at fixed p), then
/// follows the branch towards options.to. `complete` when the branch reached p = to (its last
/// point corrected at p = to exactly); otherwise `message` names the parameter and the reason.
Branch continue_branch(Problem&, const Vector& u0, const Options&);

/// The name of a special kind: "label", "test", "fold", "branch".
const char* to_string(SpecialKind);

} // namespace coulomb2d::continuation
