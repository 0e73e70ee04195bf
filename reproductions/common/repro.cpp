// The shared machinery of the figure reproductions (repro.hpp).
#include "repro.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <limits>
#include <numbers>
#include <set>
#include <sstream>

#include "alpha_points.hpp"
#include "coulomb2d/input_force.hpp"
#include "coulomb2d/output.hpp"
#include "coulomb2d/outputs/run_program.hpp"
#include "coulomb2d/scene_file.hpp"
#include "coulomb2d/solve.hpp"
#include "coulomb2d/trajectory.hpp"
#include "coulomb2d/xia_model.hpp"

#ifndef COULOMB2D_REPRO_SCENES
#define COULOMB2D_REPRO_SCENES "reproductions/scenes"
#endif

namespace coulomb2d::repro {

namespace {
constexpr double nan = std::numeric_limits<double>::quiet_NaN();

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// JSON cannot hold NaN/Inf: nlohmann writes them as null, which is what we want.
json num(double v) {
  return std::isfinite(v) ? json(v) : json(nullptr);
}
} // namespace

fs::path default_scenes_dir() {
  return COULOMB2D_REPRO_SCENES;
}

std::string fmt(double v, int precision) {
  if (std::isnan(v)) return "nan";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", precision, v);
  return buf;
}

double rel_err(double a, double b) {
  return std::abs(a - b) / std::max(std::abs(b), std::numeric_limits<double>::min());
}

// ---- Results ---------------------------------------------------------------------------------

Results::Results(std::string figure, std::string title, std::string caption, std::string summary,
                 const ReproOptions& options)
    : figure_(std::move(figure)), title_(std::move(title)), caption_(std::move(caption)),
      summary_(std::move(summary)), options_(options), start_(std::chrono::steady_clock::now()) {
  if (options_.scenes_dir.empty()) options_.scenes_dir = default_scenes_dir();
  fs::create_directories(options_.out);
  const fs::path shown = options_.destination.empty() ? options_.out : options_.destination;
  std::cout << "# " << figure_ << ": " << title_ << "\n# out: " << shown.string()
            << (options_.full ? "  (full study)" : "") << "\n# name value tolerance verdict\n";
}

bool Results::record(const std::string& name, double value, double expected, const std::string& tol,
                     double tol_value, const std::string& verdict, Kind kind,
                     const std::string& note) {
  bool ok = verdict != "fail";
  for (const auto& c : checks_)
    if (c["name"] == name) { // claims name checks: a name must be unique
      std::cout << "# error: check name recorded twice: " << name << '\n';
      ok = false;
    }
  (ok ? passed_ : failed_)++;
  std::cout << name << ' ' << fmt(value, 10) << ' ' << tol << ' ' << verdict << '\n';
  checks_.push_back({{"name", name},
                     {"value", num(value)},
                     {"expected", num(expected)},
                     {"tolerance", num(tol_value)},
                     {"verdict", verdict},
                     {"kind", kind == Kind::claim ? "claim" : "quantitative"},
                     {"note", note}});
  if (tol.rfind("<=", 0) == 0 || tol.rfind(">=", 0) == 0) checks_.back()["relation"] = tol;
  return ok;
}

bool Results::check(const std::string& name, double value, double expected, double tolerance,
                    Kind kind, const std::string& note) {
  const bool ok = std::abs(value - expected) <= tolerance; // NaN fails
  return record(name, value, expected, fmt(tolerance, 3), tolerance, ok ? "pass" : "fail", kind,
                note);
}

bool Results::check_at_most(const std::string& name, double value, double bound, Kind kind,
                            const std::string& note) {
  const bool ok = value <= bound;
  return record(name, value, bound, "<=" + fmt(bound, 4), nan, ok ? "pass" : "fail", kind, note);
}

bool Results::check_at_least(const std::string& name, double value, double bound, Kind kind,
                             const std::string& note) {
  const bool ok = value >= bound;
  return record(name, value, bound, ">=" + fmt(bound, 4), nan, ok ? "pass" : "fail", kind, note);
}

bool Results::check_true(const std::string& name, bool value, Kind kind, const std::string& note) {
  return check(name, value ? 1.0 : 0.0, 1.0, 0.0, kind, note);
}

bool Results::pin(const std::string& name, double value, double pinned, double tolerance,
                  const std::string& note) {
  const bool held = std::abs(value - pinned) <= tolerance; // NaN moves
  if (!held) ++pins_moved_;
  std::cout << "pin " << name << ' ' << fmt(value, 10) << " pinned " << fmt(pinned, 10) << " +- "
            << fmt(tolerance, 3) << ' ' << (held ? "held" : "MOVED") << '\n';
  pins_.push_back({{"name", name},
                   {"value", num(value)},
                   {"pinned", num(pinned)},
                   {"tolerance", num(tolerance)},
                   {"status", held ? "held" : "moved"},
                   {"note", note}});
  return held;
}

void Results::claim(Claim c) {
  pending_claims_.push_back(std::move(c));
}

bool Results::passed(const std::string& name) const {
  for (const auto& c : checks_)
    if (c["name"] == name) return c["verdict"] == "pass";
  return false;
}

void Results::settle_claims() {
  for (const Claim& c : pending_claims_) {
    json evidence = json::array(), failing = json::array();
    for (const std::string& name : c.checks) {
      const json* found = nullptr;
      for (const auto& k : checks_)
        if (k["name"] == name) found = &k;
      if (!found) {
        failing.push_back(name + " (not recorded)");
        evidence.push_back({{"name", name}, {"verdict", "missing"}});
        continue;
      }
      evidence.push_back({{"name", name}, {"verdict", (*found)["verdict"]}});
      if ((*found)["verdict"] != "pass") failing.push_back(name);
    }
    std::string verdict;
    if (c.checks.empty())
      verdict = "fail"; // a claim that rests on no check is not a finding
    else if (failing.empty())
      verdict = c.paper_holds ? "reproduced" : "documented discrepancy";
    else
      verdict = "fail";
    if (c.checks.empty()) failing.push_back("(the claim names no check)");
    if (verdict == "fail") ++claims_failed_;
    claims_.push_back({{"claim", c.claim},
                       {"paper", c.paper},
                       {"ours", c.ours},
                       {"verdict", verdict},
                       {"explanation", c.explanation},
                       {"paper_statement_holds", c.paper_holds},
                       {"checks", evidence},
                       {"failed_checks", failing}});
    std::cout << "# claim: " << c.claim << " -- " << verdict;
    if (!failing.empty()) std::cout << " (failed: " << failing.dump() << ")";
    std::cout << " (paper: " << c.paper << "; ours: " << c.ours << ")\n";
  }
  pending_claims_.clear();
}

void Results::assumption(const std::string& name, const json& value, const std::string& why,
                         const std::string& sensitivity) {
  assumptions_.push_back(
      {{"name", name}, {"value", value}, {"why", why}, {"sensitivity", sensitivity}});
}

void Results::figure(const std::string& png, const std::string& svg, const std::string& caption) {
  figures_.push_back({{"png", png}, {"svg", svg}, {"caption", caption}});
}

void Results::note(const std::string& line) {
  std::cout << "# " << line << '\n';
}

Progress::Progress(std::string study, int total)
    : study_(std::move(study)), total_(total), start_(std::chrono::steady_clock::now()) {}

void Progress::step(const std::string& what) {
  ++done_;
  const double secs = seconds_since(start_);
  std::cout << "# [" << study_ << " " << done_ << "/" << total_ << "] " << what << ", "
            << fmt(secs, 3) << " s elapsed";
  if (done_ < total_)
    std::cout << ", about " << fmt(secs / done_ * (total_ - done_), 2) << " s remaining";
  std::cout << std::endl;
}

int Results::finish() {
  settle_claims();
  const double secs = seconds_since(start_);
  // The folder the user named (not its staging folder), as valid UTF-8: a Latin-1 path is written
  // with U+FFFD in place of its invalid bytes, and results.json says so.
  const fs::path dest = options_.destination.empty() ? options_.out : options_.destination;
  bool replaced = false;
  const std::string command = valid_utf8("coulomb2d reproduce " + figure_ + " --out " +
                                             dest.string() + (options_.full ? " --full" : ""),
                                         &replaced);
  json j = {{"figure", figure_},           {"title", title_},
            {"caption", caption_},         {"summary_of_claim", summary_},
            {"command", command},          {"full_study", options_.full},
            {"scenes", scenes_},           {"assumptions", assumptions_},
            {"checks", checks_},           {"claims", claims_},
            {"regression_pins", pins_},    {"figures", figures_},
            {"convergence", convergence_}, {"readings", readings_},
            {"timing_seconds", secs},      {"passed", passed_},
            {"failed", failed_},           {"claims_failed", claims_failed_},
            {"pins_moved", pins_moved_}};
  for (auto& [k, v] : extra_.items()) j[k] = v;
  if (replaced) j["replaced_invalid_utf8"] = json::array({"command"});
  // Written into the output folder, which is a staging folder swapped in whole afterwards
  // (output_folder.hpp): no temporary file is needed for atomicity.
  const fs::path file = options_.out / "results.json";
  {
    std::ofstream f(file);
    f << j.dump(2, ' ', false, json::error_handler_t::replace) << '\n';
    f.flush();
    if (!f) throw std::runtime_error("cannot write " + file.string());
  }
  std::cout << "# time " << fmt(secs, 3) << " s; results: " << (dest / "results.json").string()
            << '\n';
  if (!pins_.empty())
    std::cout << "# regression pins: " << pins_.size() - pins_moved_ << " held, " << pins_moved_
              << " moved (pins decide no verdict)\n";
  if (!claims_.empty())
    std::cout << "# claims: " << claims_.size() - claims_failed_ << " earned, " << claims_failed_
              << " failed\n";
  std::cout << passed_ << " passed, " << failed_ << " failed\n";
  return failed_ == 0 && claims_failed_ == 0 && pins_moved_ == 0 ? 0 : 1;
}

// ---- scenes and runs -------------------------------------------------------------------------

Scene load_scene(const ReproOptions& o, const std::string& file) {
  return read_scene((o.scenes_dir.empty() ? default_scenes_dir() : o.scenes_dir) / file);
}

Scene with_model(Scene scene, Model model, std::optional<double> alpha) {
  scene.run.model = model;
  scene.run.method = Method::automatic;
  if (alpha) scene.run.alpha = *alpha;
  return scene;
}

namespace {

// The run of `scene` by `solver` with the last keep_periods statistics periods recorded, timed.
Run run_with(Solution (*solver)(const Scene&, const SolveOptions&), const std::string& label,
             const Scene& scene, double keep_periods) {
  Run r;
  r.label = label;
  r.scene = scene;
  SolveOptions o;
  const double T = statistics_period(scene).value_or(run_duration(scene));
  o.record_from = std::max(0.0, run_duration(scene) - keep_periods * T);
  const auto t0 = std::chrono::steady_clock::now();
  r.sol = solver(scene, o);
  r.seconds = seconds_since(t0);
  r.an = analyse(scene, r.sol);
  return r;
}

} // namespace

Run run(const std::string& label, const Scene& scene, double keep_periods) {
  return run_with(&solve, label, scene, keep_periods);
}

Run run_event_2d(const std::string& label, Scene scene, double keep_periods) {
  scene.run.model = Model::exact;
  scene.run.method = Method::event;
  return run_with(&solve_exact_event, label, scene, keep_periods);
}

FrictionAt friction_at(const Scene& scene, double t, const State& s) {
  const Vec2 F = scene.forcing.value(t), q = position(s), v = velocity(s);
  if (scene.run.model == Model::exact) {
    const Vec2 Fin = input_force(scene.system, F, q, v);
    const double speed = norm(v);
    if (speed > 0) return {scene.system.mu_k * (v / speed), std::atan2(v.y, v.x), Fin};
    const double m = norm(Fin);
    const double th = m > 0 ? std::atan2(Fin.y, Fin.x) : nan;
    if (m <= scene.system.mu_s) return {Fin, th, Fin};
    return {scene.system.mu_k * (Fin / m), th, Fin};
  }
  const XiaParameters p{scene.system, scene.run.alpha, scene.run.model == Model::xia_isotropic,
                        scene.run.stick_resultant};
  const XiaForces f = xia_forces(p, F, q, v);
  return {f.friction, f.theta ? *f.theta : nan, f.F_in};
}

Locus friction_locus(const Run& r) {
  Locus L;
  L.min_friction = std::numeric_limits<double>::infinity();
  L.stuck_max = nan;
  const double mu_k = r.scene.system.mu_k;
  for (const Sample& s : r.sol.samples) {
    if (s.t < r.an.window.begin || s.t > r.an.window.end) continue;
    const double f = norm(s.friction), speed = norm(velocity(s.state));
    L.max_friction = std::max(L.max_friction, f);
    L.min_friction = std::min(L.min_friction, f);
    const bool stuck = r.sol.exact_stick ? speed == 0.0 : speed <= r.an.stick_speed;
    if (stuck) {
      ++L.stuck_samples;
      L.stuck_max = std::isnan(L.stuck_max) ? f : std::max(L.stuck_max, f);
    } else {
      ++L.sliding_samples;
      L.slide_max_dev = std::max(L.slide_max_dev, std::abs(f - mu_k));
    }
  }
  if (!std::isfinite(L.min_friction)) L.min_friction = nan;
  return L;
}

json run_summary(const Run& r) {
  const Analysis& a = r.an;
  const Locus L = friction_locus(r);
  json stick = json::array();
  for (const StickInterval& s : a.stick_intervals)
    stick.push_back({{"begin", s.begin}, {"end", s.end}, {"x", s.position.x}, {"y", s.position.y}});
  return {{"status", std::string(to_string(r.sol.status))},
          {"message", r.sol.message},
          {"period", a.period ? json(*a.period) : json(nullptr)},
          {"periods", a.periods},
          {"steady", a.steady},
          {"steady_residual", num(a.steady_residual)},
          {"orbit", a.shape.orbit},
          {"orbit_shape",
           {{"extent", a.shape.extent},
            {"line_residual", num(a.shape.line_residual)},
            {"ellipse_residual", num(a.shape.ellipse_residual)},
            {"axis_ratio", num(a.shape.axis_ratio)}}},
          {"max_abs_x", a.max_abs_x},
          {"max_abs_y", a.max_abs_y},
          {"stops_per_period", a.stops_per_period},
          {"stops_x_per_period", a.stops_x_per_period},
          {"stops_y_per_period", a.stops_y_per_period},
          {"stops_per_x_cycle", num(a.stops_per_x_cycle)},
          {"stops_per_y_cycle", num(a.stops_per_y_cycle)},
          {"events_per_period", a.events_per_period},
          {"stick_fraction", a.stick_fraction},
          {"stick_speed_threshold", a.stick_speed},
          {"stick_intervals", stick},
          {"friction_locus",
           {{"max", L.max_friction},
            {"min", num(L.min_friction)},
            {"sliding_max_deviation_from_mu_k", L.slide_max_dev},
            {"stuck_max", num(L.stuck_max)},
            {"sliding_samples", L.sliding_samples},
            {"stuck_samples", L.stuck_samples},
            {"limit_mu_s", r.scene.system.mu_s}}},
          {"stats",
           {{"steps", r.sol.stats.steps},
            {"rejected", r.sol.stats.rejected},
            {"rhs_calls", r.sol.stats.rhs_calls},
            {"events", r.sol.stats.events}}},
          {"seconds", r.seconds}};
}

json scene_entry(const Run& r, const std::string& file) {
  json j = {{"name", r.label},
            {"file", file},
            {"model", std::string(to_string(r.scene.run.model))},
            {"solver", r.sol.solver},
            {"stick_resultant", std::string(to_string(r.scene.run.stick_resultant))},
            {"summary", run_summary(r)}};
  if (r.scene.run.model != Model::exact) j["alpha"] = r.scene.run.alpha;
  return j;
}

// ---- figures ---------------------------------------------------------------------------------

int DataFile::block(const std::string& name, const std::string& columns) {
  if (blocks_ > 0) text_ += "\n\n";
  text_ += "# " + name + "\n# " + columns + "\n";
  return blocks_++;
}

void DataFile::row(const std::vector<double>& values) {
  char buf[40];
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (std::isnan(values[i]))
      std::snprintf(buf, sizeof buf, "%sNaN", i ? " " : "");
    else
      std::snprintf(buf, sizeof buf, "%s%.12g", i ? " " : "", values[i]);
    text_ += buf;
  }
  text_ += '\n';
}

void DataFile::write() const {
  std::ofstream f(file_);
  f << text_;
  if (!f) throw std::runtime_error("cannot write " + file_.string());
}

std::string render_gnuplot(const fs::path& out, const std::string& stem, const std::string& body,
                           int width, int height, const std::string& caption) {
  const fs::path gp = out / (stem + ".gp");
  {
    std::ofstream f(gp);
    // The caption is a comment: no line break of it may start a command.
    std::string comment = caption;
    for (char& c : comment)
      if (c == '\n' || c == '\r') c = ' ';
    f << "# " << comment << "\n# Re-render: cd to this folder and run `gnuplot " << stem
      << ".gp` (the data are in the .dat files beside it).\n"
      << "set encoding utf8\n";
    f << "set terminal pngcairo size " << width << "," << height
      << " enhanced font 'Sans,9'\nset output '" << stem << ".png'\n"
      << body << "\nunset multiplot\nset output\n";
    f << "reset\nset terminal svg size " << width << "," << height
      << " enhanced font 'Sans,9' background '#ffffff'\nset output '" << stem << ".svg'\n"
      << body << "\nunset multiplot\nset output\n";
    f.flush();
    if (!f) return "cannot write " + gp.string();
  }
  // gnuplot runs in the output folder with the script's own name as its one argument, started
  // with an argument vector: no shell, so no byte of the folder's path (a quote in O'Brien/fig6,
  // a `'; touch x; '`) is ever interpreted.
  const fs::path log = out / (stem + ".gnuplot.log");
  const outputs::ProgramResult r = outputs::run_program({"gnuplot", stem + ".gp"}, out, log);
  std::string why = r.ok() ? "" : r.error;
  std::error_code ec;
  for (const char* ext : {".png", ".svg"})
    if (why.empty() && !(fs::file_size(out / (stem + ext), ec) > 0 && !ec))
      why = "gnuplot wrote no " + stem + ext;
  if (why.empty() && fs::file_size(log, ec) == 0 && !ec) fs::remove(log, ec);
  return why;
}

bool render(Results& res, const std::string& stem, const std::string& body, int width, int height,
            const std::string& caption) {
  const std::string why = render_gnuplot(res.out(), stem, body, width, height, caption);
  if (!why.empty()) {
    // Loudly: a failed check (the exit code says so), not just a note.
    res.check_true(stem + "_figure_drawn", false, Kind::quantitative,
                   "gnuplot could not draw " + stem + ": " + why + " (see " + stem +
                       ".gnuplot.log)");
    std::cerr << "error: gnuplot could not draw " << stem << ": " << why << " (see " << stem
              << ".gnuplot.log)\n";
    return false;
  }
  res.figure(stem + ".png", stem + ".svg", caption);
  return true;
}

std::string gnuplot_text(std::string_view text) {
  // Single quotes: gnuplot processes no backslash escape in them, and '' is a quote. A control
  // character (a line break would end the command) becomes a space; bytes that are not UTF-8
  // become U+FFFD (the SVG must stay valid XML).
  std::string s = "'";
  for (char c : valid_utf8(text)) {
    if (c == '\'')
      s += "''";
    else if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f)
      s += ' ';
    else
      s += c;
  }
  return s + "'";
}

int samples_block(DataFile& d, const Run& r, const std::string& name) {
  const int idx =
      d.block(name + " (" + r.sol.solver + ", the run's samples in the window)",
              "t x y vx vy F_mu_x F_mu_y |F_mu| theta F_in_x F_in_y forcing_x forcing_y speed");
  const Interval w = plot_window(r);
  for (const Sample& s : r.sol.samples) {
    if (!(s.t >= w.begin && s.t <= w.end)) continue;
    const Vec2 F = r.scene.forcing.value(s.t), q = position(s.state), v = velocity(s.state);
    const Vec2 Fin = input_force(r.scene.system, F, q, v);
    d.row({s.t, q.x, q.y, v.x, v.y, s.friction.x, s.friction.y, norm(s.friction), s.theta, Fin.x,
           Fin.y, F.x, F.y, norm(v)});
  }
  return idx;
}

Interval plot_window(const Run& r) {
  if (r.an.window_kind != WindowKind::none) return r.an.window;
  return {r.sol.t_begin, r.sol.t_end}; // a run that did not finish: what it stored
}

int trajectory_block(DataFile& d, const Run& r, const std::string& name, int n) {
  const int idx =
      d.block(name + " (" + r.sol.solver + ", last period)",
              "t x y vx vy F_mu_x F_mu_y |F_mu| theta F_in_x F_in_y forcing_x forcing_y speed");
  const Interval w = plot_window(r);
  for (int j = 0; j <= n; ++j) {
    const double t = w.begin + w.length() * j / n;
    const State s = interpolate(r.sol, t);
    const FrictionAt f = friction_at(r.scene, t, s);
    const Vec2 F = r.scene.forcing.value(t);
    d.row({t, s[ix], s[iy], s[ivx], s[ivy], f.friction.x, f.friction.y, norm(f.friction), f.theta,
           f.F_in.x, f.F_in.y, F.x, F.y, norm(velocity(s))});
  }
  return idx;
}

// ---- convergence -----------------------------------------------------------------------------

double fit_order(const std::vector<double>& h, const std::vector<double>& err) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  int n = 0;
  for (std::size_t i = 0; i < h.size() && i < err.size(); ++i) {
    if (!(err[i] > 0) || !std::isfinite(err[i]) || !(h[i] > 0)) continue;
    const double x = std::log(h[i]), y = std::log(err[i]);
    sx += x;
    sy += y;
    sxx += x * x;
    sxy += x * y;
    ++n;
  }
  if (n < 2) return nan;
  const double den = n * sxx - sx * sx;
  return den != 0 ? (n * sxy - sx * sy) / den : nan;
}

namespace {
// What every row of a sweep says of its run: the solver, how it ended, and what it cost.
json run_row(const Run& r) {
  return {{"solver", r.sol.solver},
          {"status", std::string(to_string(r.sol.status))},
          {"seconds", r.seconds},
          {"steps", r.sol.stats.steps},
          {"rhs_calls", r.sol.stats.rhs_calls}};
}
} // namespace

json alpha_sweep(Results& res, const Scene& base, const Run& exact, Model model,
                 const std::vector<double>& alphas, double periods) {
  json rows = json::array();
  const bool full = res.options().full;
  Progress progress("alpha sweep " + std::string(to_string(model)),
                    static_cast<int>(alphas.size()));
  for (double alpha : alphas) {
    const AlphaPoint pt =
        converged_point(base, exact, model, alpha, default_ladder(alpha, full), periods);
    rows.push_back(pt.to_json());
    const std::string what = "alpha " + fmt(alpha) + ": " + pt.method + " rtol " + fmt(pt.rtol, 2) +
                             ", error " + fmt(pt.err, 3) + " (" + pt.verdict + "), stops " +
                             fmt(pt.stops) + " (exact " + fmt(exact.an.stops_per_period) + ")";
    if (full)
      progress.step(what);
    else
      res.note("alpha sweep " + std::string(to_string(model)) + " " + what);
  }
  return rows;
}

json step_sweep(const Scene& base, const Run& ref, Method method, const std::string& param,
                const std::vector<double>& values, Progress* progress) {
  json rows = json::array();
  for (double v : values) {
    Scene s = base;
    s.run.method = method;
    s.run.max_steps = 400'000;
    if (param == "dt")
      s.run.dt = v;
    else
      s.run.rtol = v, s.run.atol = v / 100;
    const Run r = run(param + " " + fmt(v), s);
    double err = nan;
    if (r.sol.ok() && ref.sol.ok()) {
      const State a = interpolate(r.sol, r.sol.t_end), b = interpolate(ref.sol, r.sol.t_end);
      double e2 = 0;
      for (int k = 0; k < 4; ++k) e2 += (a[k] - b[k]) * (a[k] - b[k]);
      err = std::sqrt(e2);
    }
    json row = run_row(r);
    row.update({{param, v},
                {"method", std::string(to_string(method))},
                {"err_final_state", num(err)},
                {"err_max_abs_x", num(std::abs(r.an.max_abs_x - ref.an.max_abs_x))},
                {"err_max_abs_y", num(std::abs(r.an.max_abs_y - ref.an.max_abs_y))}});
    rows.push_back(std::move(row));
    if (progress)
      progress->step(std::string(to_string(method)) + " " + param + " " + fmt(v, 3) + ": " +
                     std::string(to_string(r.sol.status)) + ", final-state error " + fmt(err, 3) +
                     ", " + fmt(r.seconds, 3) + " s");
  }
  return rows;
}

namespace {
std::vector<double> column(const json& rows, const std::string& key) {
  std::vector<double> v;
  for (const auto& r : rows)
    v.push_back(r.contains(key) && r[key].is_number() ? r[key].get<double>() : nan);
  return v;
}
} // namespace

namespace {
// The smallest positive error anywhere in the study, for the floor of the log axes.
double smallest_error(const json& j) {
  double m = std::numeric_limits<double>::infinity();
  if (j.is_object())
    for (auto& [k, v] : j.items()) {
      if (v.is_number() && k.rfind("err", 0) == 0 && v.get<double>() > 0)
        m = std::min(m, v.get<double>());
      else if (v.is_structured())
        m = std::min(m, smallest_error(v));
    }
  else if (j.is_array())
    for (const auto& v : j) m = std::min(m, smallest_error(v));
  return m;
}
} // namespace

json convergence_figures(Results& res, const std::string& stem, const json& c) {
  DataFile d(res.out() / (stem + ".dat"));
  // A zero error has no place on a log axis: it is drawn as a cross at the axis floor (a decade
  // below the smallest positive error of the study), with a key entry that says so, never
  // dropped. The floor column of y is y's column + ys.size() + 1 (after `seconds`).
  const double smallest = smallest_error(c);
  const double floor =
      std::isfinite(smallest) ? std::pow(10.0, std::floor(std::log10(smallest)) - 1) : 1e-16;
  std::set<std::pair<int, int>> zeros; // (block, column) with an error exactly 0
  auto put = [&](const std::string& name, const json& rows, const std::string& x,
                 const std::vector<std::string>& ys) {
    std::string cols = x;
    for (const auto& y : ys) cols += " " + y;
    cols += " seconds";
    for (const auto& y : ys) cols += " " + y + "_is_0_at_floor";
    const int i = d.block(name, cols);
    for (const auto& r : rows) {
      std::vector<double> row{r[x].get<double>()}, zero;
      for (std::size_t k = 0; k < ys.size(); ++k) {
        const auto& y = ys[k];
        const double v = r.contains(y) && r[y].is_number() ? r[y].get<double>() : nan;
        row.push_back(v > 0 ? v : nan);
        zero.push_back(v == 0 ? floor : nan);
        if (v == 0) zeros.insert({i, static_cast<int>(k) + 2});
      }
      row.push_back(r["seconds"].get<double>());
      row.insert(row.end(), zero.begin(), zero.end());
      d.row(row);
    }
    return i;
  };
  // Integrator-converged points and the others apart (an unconverged point is drawn open, never
  // dropped silently).
  auto split = [](json rows) {
    for (auto& r : rows) {
      const bool ok = r.value("integrator_converged", false);
      r["err_converged"] = ok ? r["err_amplitude"] : json(nullptr);
      r["err_unconverged"] = ok ? json(nullptr) : r["err_amplitude"];
    }
    return rows;
  };
  const std::vector<std::string> aerr{"err_converged", "err_unconverged", "err_stick_fraction",
                                      "err_stops"};
  const int ia = put("alpha sweep (xia)", split(c.value("alpha", json::array())), "alpha", aerr);
  const int iai = put("alpha sweep (xia-isotropic)",
                      split(c.value("alpha_isotropic", json::array())), "alpha", aerr);
  const int ir = put("rk4 on xia vs dt", c.value("dt_rk4", json::array()), "dt",
                     {"err_final_state", "err_max_abs_x"});
  const int im = put("moreau on exact vs dt", c.value("dt_moreau", json::array()), "dt",
                     {"err_final_state", "err_max_abs_x"});
  const int id = put("dopri5 on xia vs rtol", c.value("rtol_dopri5", json::array()), "rtol",
                     {"err_final_state", "err_max_abs_x"});
  const int ie = put("event on exact vs rtol", c.value("rtol_event", json::array()), "rtol",
                     {"err_final_state", "err_max_abs_x"});
  d.write();
  const std::string f = "'" + d.name() + "'";
  auto o = [&](const char* key) {
    const auto& ord = c.value("orders", json::object());
    return ord.contains(key) && ord[key].is_number() ? fmt(ord[key].get<double>(), 3) : "nan";
  };
  // The zero markers of a block's column y (x column `xc`; ys = the block's error columns).
  auto zero = [&](int block, int y, int n_ys, const std::string& what, int xc = 1) {
    if (!zeros.count({block, y})) return std::string();
    return ", '' index " + std::to_string(block) + " u " + std::to_string(xc) + ":" +
           std::to_string(y + n_ys + 1) + " w p pt 2 ps 2 lw 2 t '" + what +
           ": error exactly 0 (drawn at " + fmt(floor, 2) + ")'";
  };
  const json refs = c.value("reference_solvers", json::object());
  auto ref = [&](const char* model) { return gnuplot_text(refs.value(model, std::string(model))); };
  std::ostringstream gp;
  gp << "set multiplot layout 2,2 title 'Convergence study: " << stem.substr(0, stem.find('_'))
     << "' noenhanced\n"
     << "set logscale xy\nset format x '10^{%L}'\nset format y '10^{%L}'\nset grid\n"
     << "set key outside below font ',8' maxrows 3\n"
     << "set title 'Xia against the exact law as {/Symbol a} grows'\nset xlabel '{/Symbol a}'\n"
     << "set ylabel \"amplitude error vs the exact run:\\nmax(|{/Symbol D}max|x||, "
        "|{/Symbol D}max|y||)\"\n"
     << "plot " << f << " index " << ia
     << " u 1:2 w lp pt 7 t 'per-component (converged)', '' index " << ia
     << " u 1:3 w p pt 6 ps 1.5 t 'per-component (integrator not converged)', '' index " << iai
     << " u 1:2 w lp pt 5 t 'isotropic (converged)', '' index " << iai
     << " u 1:3 w p pt 4 ps 1.5 t 'isotropic (not converged)', '' index " << ia
     << " u 1:4 w lp dt 2 pt 9 t '|{/Symbol D} stick fraction| vs exact (per-comp.)'"
     << zero(ia, 2, 4, "per-component") << zero(iai, 2, 4, "isotropic")
     << zero(ia, 4, 4, "stick fraction")
     << "\n"
     // err_final_state: the 2-norm of (x, y, x', y') at t_end against the same model solved
     // tightly (step_sweep).
     << "set ylabel \"final-state error ||(x,y,x',y')(t_{end}) - reference||_2\\n(reference: "
        "the same model, tight; key)\"\n"
     << "set title 'fixed step: final-state error vs dt'\nset xlabel 'dt'\n"
     << "plot " << f << " index " << ir << " u 1:2 w lp pt 7 t 'rk4 on xia (p=" << o("rk4_dt")
     << ") vs '." << ref("xia") << ", '' index " << im
     << " u 1:2 w lp pt 5 t 'moreau on exact (p=" << o("moreau_dt") << ") vs '." << ref("exact")
     << zero(ir, 2, 2, "rk4") << zero(im, 2, 2, "moreau") << "\n"
     << "set title 'adaptive: final-state error vs rtol'\nset xlabel 'rtol'\n"
     << "plot " << f << " index " << id
     << " u 1:2 w lp pt 7 t 'dopri5 on xia (p=" << o("dopri5_rtol") << ") vs '." << ref("xia")
     << ", '' index " << ie << " u 1:2 w lp pt 5 t 'event on exact (p=" << o("event_rtol")
     << ") vs '." << ref("exact") << zero(id, 2, 2, "dopri5") << zero(ie, 2, 2, "event") << "\n"
     << "set title 'work-precision: final-state error vs wall time'\nset xlabel 'seconds'\n"
     << "set format x '%g'\n"
     << "plot " << f << " index " << ir << " u 4:2 w lp pt 7 t 'rk4', '' index " << im
     << " u 4:2 w lp pt 5 t 'moreau', '' index " << id << " u 4:2 w lp pt 9 t 'dopri5', '' index "
     << ie << " u 4:2 w lp pt 11 t 'event'" << zero(ir, 2, 2, "rk4", 4)
     << zero(im, 2, 2, "moreau", 4) << zero(id, 2, 2, "dopri5", 4) << zero(ie, 2, 2, "event", 4)
     << "\n";
  render(res, stem, gp.str(), 1100, 950,
         "Convergence: Xia's model against the exact one as alpha grows (amplitude error); "
         "fixed-step and adaptive methods against dt and rtol (the 2-norm of the final-state "
         "error against the same model solved tightly), with the fitted orders; "
         "work-precision. An error exactly 0 is a cross at the axis floor.");
  return json::array({{{"png", stem + ".png"}, {"svg", stem + ".svg"}, {"dat", d.name()}}});
}

void convergence_study(Results& res, const std::string& fig, const Scene& scene, const Run& exact,
                       double alpha, double periods, double alpha_periods) {
  const bool full = res.options().full;
  json& c = res.convergence();
  const std::vector<double> alphas = full ? std::vector<double>{10, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7}
                                          : std::vector<double>{10, 1e2, 1e3};
  // Every point is integrator-converged or says it is not (alpha_points.hpp); the sweep's runs
  // are `alpha_periods` long: the transient must have decayed (each run must be steady).
  c["alpha"] = alpha_sweep(res, scene, exact, Model::xia, alphas, alpha_periods);
  c["alpha_isotropic"] =
      alpha_sweep(res, scene, exact, Model::xia_isotropic, alphas, alpha_periods);
  c["alpha_reference"] = {{"solver", exact.sol.solver},
                          {"max_abs_x", exact.an.max_abs_x},
                          {"max_abs_y", exact.an.max_abs_y},
                          {"stick_fraction", exact.an.stick_fraction},
                          {"stops_per_period", exact.an.stops_per_period},
                          {"sweep_periods", alpha_periods}};
  for (const char* key : {"alpha", "alpha_isotropic"}) {
    std::vector<double> a, e;
    for (const auto& r : c[key])
      if (r["error_resolved"].get<bool>() && r["err_amplitude"].is_number()) {
        a.push_back(r["alpha"].get<double>());
        e.push_back(r["err_amplitude"].get<double>());
      }
    const RateFit f = fit_rate(a, e);
    c["orders"][std::string(key) + "_amplitude"] = {
        {"slope", num(f.slope)}, {"stderr", num(f.stderr_slope)}, {"points", f.points}};
  }

  // Step sweeps over a short run from the scene's start (error of the state at t_end).
  Scene xs = with_model(scene, Model::xia, alpha);
  xs.run.periods = periods;
  Scene ref_x = xs;
  ref_x.run.method = Method::dopri5;
  ref_x.run.rtol = 1e-12;
  ref_x.run.atol = 1e-14;
  const Run rx = run("xia reference", ref_x);
  const std::vector<double> dts = full ? std::vector<double>{4e-3, 2e-3, 1e-3, 5e-4, 2.5e-4}
                                       : std::vector<double>{2e-3, 1e-3, 5e-4};
  const std::vector<double> rtols = full ? std::vector<double>{1e-4, 1e-5, 1e-6, 1e-7, 1e-8, 1e-9}
                                         : std::vector<double>{1e-5, 1e-6, 1e-7};

  Scene es_ = with_model(scene, Model::exact);
  es_.run.periods = periods;
  const Run re = run("exact reference", es_);
  const std::vector<double> mdts = full ? std::vector<double>{1e-2, 5e-3, 2.5e-3, 1.25e-3, 6.25e-4}
                                        : std::vector<double>{1e-2, 5e-3, 2.5e-3};
  // The event solver at loose rtol (1e-5, 1e-7) took millions of steps on Figs. 6-8 (reported
  // to the solver's author): the default sweep stays at rtol <= 1e-9; every sweep run has a
  // step budget, so a pathological point becomes a NaN, not a hang.
  const std::vector<double> ertols = full ? std::vector<double>{1e-6, 1e-8, 1e-9, 1e-10, 1e-11}
                                          : std::vector<double>{1e-9, 1e-10, 1e-11};
  const bool event = re.sol.solver.find("analytic") == std::string::npos;
  // The full study's step sweeps take minutes: each run is a step of its progress.
  std::optional<Progress> progress;
  if (full)
    progress.emplace("step sweeps", static_cast<int>(dts.size() + rtols.size() + mdts.size() +
                                                     (event ? ertols.size() : 0)));
  Progress* pp = progress ? &*progress : nullptr;
  c["dt_rk4"] = step_sweep(xs, rx, Method::rk4, "dt", dts, pp);
  c["rtol_dopri5"] = step_sweep(xs, rx, Method::dopri5, "rtol", rtols, pp);
  c["dt_moreau"] = step_sweep(es_, re, Method::moreau, "dt", mdts, pp);
  if (event)
    c["rtol_event"] = step_sweep(es_, re, Method::event, "rtol", ertols, pp);
  else
    c["rtol_event"] = json::array(); // the 1-D analytic solver has no tolerance
  c["reference_solvers"] = {{"xia", rx.sol.solver + " rtol 1e-12"}, {"exact", re.sol.solver}};
  c["sweep_periods"] = periods;
  c["sweep_alpha"] = alpha;

  auto order = [&](const char* key, const char* param) {
    const double p = fit_order(column(c[key], param), column(c[key], "err_final_state"));
    return p;
  };
  c["orders"]["rk4_dt"] = num(order("dt_rk4", "dt"));
  c["orders"]["dopri5_rtol"] = num(order("rtol_dopri5", "rtol"));
  c["orders"]["moreau_dt"] = num(order("dt_moreau", "dt"));
  c["orders"]["event_rtol"] = num(order("rtol_event", "rtol"));
  res.note("orders: rk4 " + c["orders"]["rk4_dt"].dump() + ", dopri5(rtol) " +
           c["orders"]["dopri5_rtol"].dump() + ", moreau " + c["orders"]["moreau_dt"].dump() +
           ", event(rtol) " + c["orders"]["event_rtol"].dump());
  c["figures"] = convergence_figures(res, fig + "_convergence", c);
}

} // namespace coulomb2d::repro
