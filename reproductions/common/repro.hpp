#pragma once
// The shared machinery of the figure reproductions: options, the check recorder that
// prints `name value tolerance verdict` lines and writes results.json, scene loading, runs with
// their analysis, the friction locus, gnuplot figures and the convergence helpers.
#include <chrono>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "coulomb2d/analysis.hpp"
#include "coulomb2d/scene.hpp"
#include "coulomb2d/solution.hpp"

namespace coulomb2d::repro {

using json = nlohmann::json;
namespace fs = std::filesystem;

struct ReproOptions {
  fs::path out;         ///< output folder (created); while staged, the staging folder
  fs::path destination; ///< the folder the user named, when `out` is its staging folder
  bool full = false;    ///< the full convergence study (slow)
  fs::path scenes_dir;  ///< reproductions/scenes (default: the source folder)
};

/// The source folder of the scenes, compiled in.
fs::path default_scenes_dir();

enum class Kind { claim, quantitative };

/// A claim of the paper and the checks it rests on. Its verdict is computed from those checks
/// when the results are finished, never typed: `reproduced` (or `documented discrepancy` when
/// the checks establish that the paper's statement does not hold, paper_holds = false) only if
/// every named check was recorded and passed; otherwise `fail`, with the failing checks listed.
struct Claim {
  std::string claim;               ///< the paper's statement, short
  std::string paper;               ///< what the paper says or shows
  std::string ours;                ///< what we measured (numbers in words)
  std::string explanation;         ///< why, in a sentence or two
  std::vector<std::string> checks; ///< names of the evidence checks it rests on
  bool paper_holds = true;         ///< false: the checks establish a discrepancy with the paper
};

/// Records checks, claims, regression pins, assumptions, scenes, figures; prints each check as
/// `name value tolerance verdict` and finishes with results.json and `N passed, M failed`.
///
/// Two kinds of numbers are kept apart:
///  * evidence checks (check, check_at_most, check_at_least, check_true): a value against a
///    closed form, an invariant or an independent computation, with a derived tolerance. Claims
///    name them and their verdicts follow from them.
///  * regression pins (pin): the program's own earlier output, pinned so that a change shows.
///    A pin never decides a verdict; a pin that moved is reported (and makes the exit code 1, as
///    a regression test would) but no claim changes because of it.
class Results {
public:
  Results(std::string figure, std::string title, std::string caption, std::string summary,
          const ReproOptions& options);

  /// |value - expected| <= tolerance: pass, else fail.
  bool check(const std::string& name, double value, double expected, double tolerance, Kind kind,
             const std::string& note);
  /// value <= bound: pass (printed with tolerance "<= bound").
  bool check_at_most(const std::string& name, double value, double bound, Kind kind,
                     const std::string& note);
  /// value >= bound: pass.
  bool check_at_least(const std::string& name, double value, double bound, Kind kind,
                      const std::string& note);
  /// A boolean expectation (value 1/0, expected 1).
  bool check_true(const std::string& name, bool value, Kind kind, const std::string& note);
  /// A regression pin: |value - pinned| <= tolerance is `held`, else `moved`. Kept in
  /// results.json's "regression_pins", never in "checks", never named by a claim.
  bool pin(const std::string& name, double value, double pinned, double tolerance,
           const std::string& note);

  /// A claim; its verdict is computed in finish() from the checks it names.
  void claim(Claim c);
  /// True when a check of that name was recorded and passed (so far).
  bool passed(const std::string& name) const;
  void assumption(const std::string& name, const json& value, const std::string& why,
                  const std::string& sensitivity);
  void scene(const json& entry) { scenes_.push_back(entry); }
  void figure(const std::string& png, const std::string& svg, const std::string& caption);
  json& convergence() { return convergence_; }
  json& readings() { return readings_; }
  json& extra() { return extra_; }
  const ReproOptions& options() const { return options_; }
  const fs::path& out() const { return options_.out; }
  void note(const std::string& line); ///< an informational line on stdout

  /// Computes the claims' verdicts, writes results.json, prints `N passed, M failed` (and the
  /// pins); returns the exit code (0 when no check failed and no pin moved).
  int finish();

private:
  bool record(const std::string& name, double value, double expected, const std::string& tol,
              double tol_value, const std::string& verdict, Kind kind, const std::string& note);
  void settle_claims();
  std::string figure_, title_, caption_, summary_;
  ReproOptions options_;
  json checks_ = json::array(), claims_ = json::array(), pins_ = json::array(),
       assumptions_ = json::array(), scenes_ = json::array(), figures_ = json::array(),
       convergence_ = json::object(), readings_ = json::object(), extra_ = json::object();
  std::vector<Claim> pending_claims_;
  int passed_ = 0, failed_ = 0, claims_failed_ = 0, pins_moved_ = 0;
  std::chrono::steady_clock::time_point start_;
};

/// Progress of a long study (the --full variants): `# [i/n] what, t s elapsed, about r s
/// remaining`, flushed at once so that ctest and pipes show it as it happens.
class Progress {
public:
  Progress(std::string study, int total);
  void step(const std::string& what); ///< the next case is done
  int total() const { return total_; }

private:
  std::string study_;
  int total_, done_ = 0;
  std::chrono::steady_clock::time_point start_;
};

// ---- scenes and runs -------------------------------------------------------------------------

/// Reads reproductions/scenes/<file> (throws coulomb2d::SceneError on bad input).
Scene load_scene(const ReproOptions&, const std::string& file);

/// A scene run with its analysis and the wall time it took.
struct Run {
  std::string label;
  Scene scene;
  Solution sol;
  Analysis an;
  double seconds = 0.0;
};

/// The scene with another model (and alpha for the Xia models; method reset to automatic).
Scene with_model(Scene scene, Model model, std::optional<double> alpha = std::nullopt);
/// Solves, keeping only the last `keep_periods` statistics periods, and analyses.
Run run(const std::string& label, const Scene& scene, double keep_periods = 2.0);
/// The same with the 2-D event solver of the exact model, whatever the scene (solve() would give
/// a collinear scene to the 1-D analytic solver): checks of a 1-D reduction need the 2-D answer.
Run run_event_2d(const std::string& label, Scene scene, double keep_periods = 2.0);

/// The friction locus over the analysis window: acting friction against the limiting circle.
struct Locus {
  double max_friction = 0.0;  ///< max |F_mu|
  double min_friction = 0.0;  ///< min |F_mu|
  double slide_max_dev = 0.0; ///< max ||F_mu| - mu_k| over sliding samples (speed > threshold)
  double stuck_max = 0.0;     ///< max |F_mu| over stuck samples (NaN when none)
  int sliding_samples = 0;
  int stuck_samples = 0;
};
/// Sliding: speed above the analysis' stick threshold (exact: > 0). Stuck: below (exact: == 0).
Locus friction_locus(const Run&);

/// The summary of a run for results.json (orbit, extremes, stops in all readings, locus, stats).
json run_summary(const Run&);
/// The scenes entry {"name","file","model","solver","alpha"?, "status", "summary"}.
json scene_entry(const Run&, const std::string& file);

// ---- figures ---------------------------------------------------------------------------------

/// A .dat file of numbered data blocks (gnuplot `index N`), each headed by `# name` and columns.
class DataFile {
public:
  explicit DataFile(fs::path file) : file_(std::move(file)) {}
  /// Starts a block and returns its index.
  int block(const std::string& name, const std::string& columns);
  void row(const std::vector<double>& values);
  void write() const; ///< writes the file (NaN as "NaN")
  const fs::path& path() const { return file_; }
  std::string name() const { return file_.filename().string(); }

private:
  fs::path file_;
  std::string text_;
  int blocks_ = 0;
};

/// Writes <out>/<stem>.gp that renders the gnuplot `body` to <stem>.png (pngcairo) and
/// <stem>.svg and runs `gnuplot <stem>.gp` in `out` (no shell). Returns "" when both files were
/// written, else why not (gnuplot's messages are kept in <stem>.gnuplot.log).
std::string render_gnuplot(const fs::path& out, const std::string& stem, const std::string& body,
                           int width, int height, const std::string& caption);
/// A text as a gnuplot string literal that cannot end the command or run one: single-quoted,
/// control characters as spaces, invalid UTF-8 as U+FFFD. For any text a user wrote (a title).
std::string gnuplot_text(std::string_view text);

/// Writes <out>/<stem>.gp that renders the gnuplot `body` to <stem>.png (pngcairo) and
/// <stem>.svg, runs `gnuplot <stem>.gp` in <out>, and records the figure in the results.
/// Returns false (and notes it) when gnuplot fails.
bool render(Results&, const std::string& stem, const std::string& body, int width, int height,
            const std::string& caption);

/// Writes the last-period trajectory of a run (even time grid of n points, dense output) into a
/// block: t x y vx vy Fx Fy |F| theta Fin_x Fin_y forcing_x forcing_y speed.
/// Friction comes from the model at the interpolated state.
int trajectory_block(DataFile&, const Run&, const std::string& name, int n = 1500);

/// The run's own samples in its plot window (plot_window), one row each, with the columns of
/// trajectory_block; friction and theta as the solver recorded them, F_in from the state.
int samples_block(DataFile&, const Run&, const std::string& name);
/// The window a run's figures show: the analysis window (the last period; the whole run of a
/// scene without a period), or for a run that did not finish what it stored.
Interval plot_window(const Run&);

/// The friction of the run's model at time t and state s (exact: mu_k v/|v| sliding, the input
/// force clamped to mu_s at rest; Xia: xia_forces), and the friction direction angle (Eq. 14).
struct FrictionAt {
  Vec2 friction;
  double theta;
  Vec2 F_in;
};
FrictionAt friction_at(const Scene&, double t, const State& s);

// ---- convergence -----------------------------------------------------------------------------

/// Least-squares slope of log(err) against log(h) over the finite, positive errors (NaN if < 2).
double fit_order(const std::vector<double>& h, const std::vector<double>& err);

/// The alpha sweep: Xia's model against the exact run for each alpha, each point
/// integrator-converged or marked as not (alpha_points.hpp); runs of `periods` periods.
json alpha_sweep(Results&, const Scene& base, const Run& exact, Model model,
                 const std::vector<double>& alphas, double periods);
/// Fixed-step or adaptive sweep: error of the final state and of max|x|, max|y| against `ref`
/// (the same model solved tightly). `param` is "dt" or "rtol".
/// With `progress`, each run is one of its steps (the --full studies print them).
json step_sweep(const Scene& base, const Run& ref, Method method, const std::string& param,
                const std::vector<double>& values, Progress* progress = nullptr);
/// Plots the alpha sweep and the step sweeps log-log into <stem>.png/svg; returns the figure list.
json convergence_figures(Results&, const std::string& stem, const json& convergence);
/// Runs the standard study for a figure: the alpha sweep (Xia and its isotropic variant against
/// the exact run, integrator-converged points, runs of `alpha_periods` periods), rk4 vs dt and
/// dopri5 vs rtol on Xia at `alpha`, moreau vs dt and event vs rtol on the exact model, over
/// `periods` periods from the start. Fills results.convergence(); records no check (the figures
/// and reproductions/alpha_convergence.cpp state what the sweeps establish).
void convergence_study(Results&, const std::string& fig, const Scene& scene, const Run& exact,
                       double alpha, double periods, double alpha_periods);

// ---- numbers -------------------------------------------------------------------------------
std::string fmt(double v, int precision = 6);
double rel_err(double a, double b);

} // namespace coulomb2d::repro
