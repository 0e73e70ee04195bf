// estimate_run and check_run_budget (run_budget.hpp).
#include "coulomb2d/run_budget.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "coulomb2d/exact_model.hpp"

namespace coulomb2d {

namespace {

std::string g(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3g", v);
  return b;
}

std::string bytes(double b) {
  const char* unit[] = {"B", "KB", "MB", "GB", "TB", "PB", "EB"};
  int u = 0;
  while (b >= 1000.0 && u < 6) {
    b /= 1000.0;
    ++u;
  }
  return g(b) + " " + unit[u];
}

} // namespace

RunEstimate estimate_run(const Scene& scene, const OutputPlan& plan) {
  RunEstimate e;
  const RunSettings& run = scene.run;
  const Method method = effective_method(run);
  e.duration = run_duration(scene);
  e.step_budget = static_cast<double>(run.max_steps);
  const double D = e.duration;
  const double W = std::max(0.0, D - std::max(0.0, plan.record_from)); // the stored window
  const bool fixed = method == Method::rk4 || method == Method::moreau;
  if (fixed) e.steps = std::ceil(D / run.dt - 1e-9);
  // per unit of time: the certain samples, and whether steps add to them
  double certain_rate = 0.0; // samples per time unit that every run records
  if (run.model == Model::exact && method != Method::moreau) {
    e.output_step = exact::output_step(scene);
    certain_rate = 1.0 / e.output_step; // the grid (the event solver adds its step ends)
  } else if (fixed) {
    certain_rate = 1.0 / run.dt; // every step
  } else {
    // Xia's adaptive methods: every accepted step, at most the largest step apart
    const double w = std::max(1.0, exact::sampling_frequency(scene.forcing));
    certain_rate = 16.0 * w / (2.0 * std::numbers::pi);
    e.steps = std::ceil(D * certain_rate - 1e-9);
  }
  const double extra = fixed ? 0.0 : 3.0 * e.step_budget; // a step and up to an event's 2
  e.stored_min = std::floor(W * certain_rate);
  e.stored_max = e.stored_min + extra;
  if (plan.stream) {
    e.streamed_min = std::floor(D * certain_rate) + 1.0;
    if (plan.sample_dt) {
      e.rows_min = std::floor(D / *plan.sample_dt) + 1.0;
      e.rows_max = e.rows_min + 2.0 * e.step_budget; // (events' rows)
    } else {
      e.rows_min = std::floor(D * certain_rate) + 1.0;
      e.rows_max = e.rows_min + extra;
    }
  }
  return e;
}

std::optional<std::string> check_run_budget(const Scene& scene, const OutputPlan& plan,
                                            const RunLimits& limits) {
  const RunEstimate e = estimate_run(scene, plan);
  const RunSettings& run = scene.run;
  const Method method = effective_method(run);
  const bool fixed = method == Method::rk4 || method == Method::moreau;
  if (e.steps > e.step_budget) {
    if (fixed)
      return std::string(to_string(method)) + " with run.dt = " + g(run.dt) + " needs " +
             g(e.steps) + " steps over the run (" + g(e.duration) +
             " time units), above run.max_steps = " + g(e.step_budget) +
             ": raise run.dt or run.max_steps, or shorten run.duration / run.periods";
    return std::string(to_string(method)) + " needs at least " + g(e.steps) +
           " steps over the run (" + g(e.duration) + " time units; its largest step is " +
           g(e.duration / e.steps) + ", 1/16 of the shortest forcing period), above " +
           "run.max_steps = " + g(e.step_budget) +
           ": shorten run.duration / run.periods, or raise run.max_steps";
  }
  if (e.rows_min > limits.max_rows) {
    std::string why = "--out would write at least " + g(e.rows_min) + " trajectory rows (" +
                      bytes(e.rows_min * e.row_bytes) + " of CSV) over " + g(e.duration) +
                      " time units, above the limit of " + g(limits.max_rows) +
                      " rows: shorten run.duration / run.periods";
    const double H = e.duration / limits.max_rows;
    if (e.streamed_min <= limits.max_streamed_samples)
      why += plan.sample_dt ? ", or give a --sample-dt of at least " + g(H)
                            : ", or write a uniform grid with --sample-dt (at least " + g(H) + ")";
    return why;
  }
  if (plan.sample_dt && e.streamed_min > limits.max_streamed_samples)
    return "--sample-dt resamples the solver's samples, at least " + g(e.streamed_min) + " over " +
           g(e.duration) + " time units" +
           (e.output_step > 0.0 ? " (its output grid is " + g(e.output_step) + ")" : "") +
           ", above the limit of " + g(limits.max_streamed_samples) +
           ": shorten run.duration / run.periods";
  if (e.stored_min > limits.max_stored_samples)
    return "the analysis window (" + g(e.duration - std::max(0.0, plan.record_from)) +
           " time units) would store at least " + g(e.stored_min) + " samples (" +
           bytes(e.stored_min * e.sample_bytes) + "), above the limit of " +
           g(limits.max_stored_samples) + ": give a shorter run.period" +
           (e.output_step > 0.0 ? " (the output grid is " + g(e.output_step) + ")" : "");
  return std::nullopt;
}

} // namespace coulomb2d
